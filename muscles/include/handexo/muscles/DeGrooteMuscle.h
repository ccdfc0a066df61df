#pragma once
/// \file
/// A musculotendon unit on a via-point path with De Groote et al. 2016's smooth curves (the
/// model of OpenSim Moco's DeGrooteFregly2016Muscle; DeGrooteCurves.h), fixed-width pennation
/// and a rigid tendon.
///
/// \par XML
/// `<DeGrooteMuscle name="FDP" max_isometric_force="68.27" optimal_fiber_length="0.0749"
/// tendon_slack_length="0.2935" pennation_angle_deg="7">` with two or more `<PathPoint>`
/// children: the attributes of `<HillMuscle>` that both models share, so renaming the element
/// switches the curves.
///
/// \par Theory
/// Rigid tendon (MuscleFiber.h, calcRigidTendonFiberState): l_T = l_ts, l_M from the path and
/// the fixed pennation height, v_M = v_MT cos(alpha). Forces along the tendon:
/// max active F0 fL(l~) fV(v~) cos(alpha) (clamped at 0, as OpenSim's static optimization
/// sees it), passive F0 fPE(l~) cos(alpha), tension F0 (a fL fV + fPE) cos(alpha). A slack
/// path (L_MT < l_ts) folds the fibre perpendicular to the tendon: no force.
///
/// \par Scope
/// No compliant tendon yet: the tendon curve (DeGrooteCurves.h) is there, the fibre-tendon
/// equilibrium for forward use is not; `tendon="compliant"` is refused at parse time.

#include "handexo/muscles/DeGrooteMuscleSpec.h"
#include "handexo/muscles/Muscle.h"
#include "handexo/muscles/MuscleFiber.h"

namespace handexo {

class DeGrooteMuscle : public MuscleOf<DeGrooteMuscleSpec> {
public:
    using MuscleOf::MuscleOf;
    /// Parameters, path length, moment arms, fibre state and forces at `state` (Velocity).
    void describe(const Model& model, const SimTK::State& state,
                  nlohmann::json& out) const override;
    static std::shared_ptr<const AttributeTable> attributes();
    /// Muscle's outputs, then fiber_length and normalized_fiber_length.
    static std::shared_ptr<const OutputTable> outputs();

    /// Rigid-tendon fibre kinematics at path length L_MT (m) and lengthening speed v_MT (m/s).
    FiberState calcFiberState(double pathLength, double lengtheningSpeed) const;
    /// max(0, F0 fL fV cos(alpha)), N.
    double calcMaxActiveForce(double pathLength, double lengtheningSpeed) const override;
    /// F0 fPE cos(alpha), N.
    double calcPassiveForce(double pathLength, double lengtheningSpeed) const override;
    /// F0 (a fL fV + fPE) cos(alpha), N.
    double calcTension(double pathLength, double lengtheningSpeed,
                       double activation) const override;
};

}  // namespace handexo
