#pragma once
/// \file
/// A Hill-type musculotendon unit on a via-point path: Thelen 2003 curves (OpenSim's
/// Thelen2003Muscle), fixed-width pennation, rigid or compliant tendon.
///
/// \par XML
/// `<HillMuscle name="FDP" max_isometric_force="68.27" optimal_fiber_length="0.0749"
/// tendon_slack_length="0.2935" pennation_angle_deg="7">` with two or more
/// `<PathPoint body="..." location="x y z"/>` children (origin first, insertion last).
///
/// \par In the system
/// addToSystem adds one Force::Custom that pulls the path with the tension T the State holds, a
/// discrete variable of the force subsystem (0 N unless a study sets it through bindTension());
/// nothing else of the muscle lives in the State (no activation or fibre-length states). Static
/// optimization reads the moment arms (bindPath()) and the maximum attainable force
/// (calcMaxActiveForce) at each frame and sets T = a * fmax (passive force not applied, as in
/// OpenSim's static optimization).
///
/// \par Outputs
/// All functions of the path length L_MT (m) and lengthening speed v_MT (m/s); see MuscleFiber.h
/// for the equations. Valid for any L_MT; a path shorter than l_ts is reported slack.

#include "handexo/base/Component.h"
#include "handexo/base/Output.h"
#include "handexo/muscles/AppliedTension.h"
#include "handexo/muscles/HillMuscleSpec.h"
#include "handexo/muscles/MuscleFiber.h"
#include "handexo/muscles/MusclePath.h"

namespace handexo {

class HillMuscle : public ComponentOf<HillMuscleSpec> {
public:
    using ComponentOf::ComponentOf;
    ComponentKind kind() const override { return ComponentKind::Muscle; }
    void validate(Diagnostics& diagnostics) const override;
    void connect(ConnectContext& context) override;
    std::vector<std::string> requiredBodies() const override;
    void addToSystem(SystemBuilder& builder) const override;
    /// Parameters, path length, moment arms, fibre state and forces at `state` (Velocity).
    void describe(const Model& model, const SimTK::State& state,
                  nlohmann::json& out) const override;
    static std::shared_ptr<const AttributeTable> attributes();

    bool isTendonCompliant() const { return spec().tendon == HillMuscleSpec::kCompliant; }

    /// The path bound to `model` (resolve once, evaluate every frame).
    MusclePath bindPath(const Model& model) const;
    /// The handle on this muscle's applied tension in `model` (resolve once, set every frame).
    AppliedTension bindTension(const Model& model) const;

    /// Fibre state in this muscle's tendon mode; `activation` matters only for a compliant one.
    FiberState calcFiberState(double pathLength, double lengtheningSpeed,
                              double activation = 0) const {
        return handexo::calcFiberState(spec(), pathLength, lengtheningSpeed, activation);
    }
    /// Maximum attainable force F0 fL fV cos(alpha) with a rigid tendon, N (static optimization).
    double calcMaxActiveForce(double pathLength, double lengtheningSpeed) const {
        return handexo::calcMaxActiveForce(spec(), pathLength, lengtheningSpeed);
    }
    /// Passive fibre force along the tendon at `fiber`, N.
    double calcPassiveForce(const FiberState& fiber) const {
        return calcPassiveForceAlongTendon(spec(), fiber);
    }
    /// Musculotendon tension at `activation`, N (this muscle's tendon mode).
    double calcTension(double pathLength, double lengtheningSpeed, double activation) const {
        return handexo::calcTension(spec(), pathLength, lengtheningSpeed, activation);
    }

    /// The muscle in a built model: its path and its applied tension, resolved once.
    class Handle {
    public:
        const HillMuscle& muscle() const { return *m_muscle; }
        const MusclePath& path() const { return m_path; }
        const AppliedTension& tension() const { return m_tension; }
        /// The path at `state` (Velocity), lengthening speed included.
        PathGeometry calcGeometry(const SimTK::State& state) const;

    private:
        friend class HillMuscle;
        Handle(const HillMuscle& muscle, MusclePath path, AppliedTension tension)
            : m_muscle(&muscle), m_path(std::move(path)), m_tension(tension) {}
        const HillMuscle* m_muscle;
        MusclePath m_path;
        AppliedTension m_tension;
    };
    Handle bind(const Model& model) const;

    /// length, lengthening_speed, moment_arm_<coordinate> (one per spanned coordinate),
    /// max_active_force, passive_force, tension, fiber_length, normalized_fiber_length.
    static std::shared_ptr<const OutputTable> outputs();
};

}  // namespace handexo
