#pragma once
/// \file
/// Fibre kinematics and forces of a Hill muscle from its path length and lengthening speed (pure
/// functions of a HillMuscleSpec; no Simbody).
///
/// \par Theory
/// Fixed-width pennation (OpenSim MuscleFixedWidthPennationModel): the height
/// h = l_opt sin(alpha0) is constant, so with the fibre's projection on the tendon line
/// x = L_MT - l_T the fibre length is l_M = sqrt(h^2 + x^2), cos(alpha) = x / l_M and
/// v_M = (v_MT - v_T) cos(alpha).
///  - Rigid tendon (OpenSim's ignore_tendon_compliance; what static optimization uses):
///    l_T = l_ts, v_T = 0. When L_MT < l_ts the path is slack: x is clamped to 0 (alpha = 90 deg,
///    no force along the tendon).
///  - Compliant tendon: l_M from the static equilibrium (a fL fV + fPE) cos(alpha) = fT with
///    fV = 1 (zero fibre velocity). The root is bracketed by stepping the tendon strain up from 0
///    in eps0/16 steps until the tendon force exceeds the fibre force, then bisected to machine
///    precision, so the root found is the one with the least tendon stretch. The fibre velocity
///    reported is the quasi-static one, (d l_M / d L_MT) v_MT, by a central difference.
/// Forces along the tendon: active F0 a fL fV cos(alpha), passive F0 fPE cos(alpha).

#include "handexo/muscles/HillMuscleSpec.h"

namespace handexo {

/// Fibre and tendon kinematics at one instant.
struct FiberState {
    double fiberLength = 0;              ///< l_M, m
    double fiberVelocity = 0;            ///< v_M, m/s, lengthening positive
    double normalizedFiberLength = 0;    ///< l_M / l_opt
    double normalizedFiberVelocity = 0;  ///< v_M / (l_opt v_max)
    double pennationAngle = 0;           ///< alpha, rad
    double cosPennation = 1;             ///< cos(alpha)
    double tendonLength = 0;             ///< l_T, m
    double tendonStrain = 0;             ///< l_T / l_ts - 1 (0 for a rigid tendon)
    bool slack = false;                  ///< path shorter than the tendon slack length
};

/// What the fibre kinematics need of any fibre model (DeGrooteMuscle's; HillMuscleSpec has the
/// same members).
struct FiberGeometry {
    double optimal_fiber_length = 0;       ///< l_opt, m
    double tendon_slack_length = 0;        ///< l_ts, m
    double pennation_angle = 0;            ///< alpha0 at l_opt, rad
    double max_contraction_velocity = 10;  ///< v_max, optimal fibre lengths per second (1/s)
};

/// Rigid-tendon kinematics from the path length L_MT (m) and lengthening speed v_MT (m/s).
FiberState calcRigidTendonFiberState(const HillMuscleSpec& m, double pathLength,
                                     double lengtheningSpeed);
/// The same for any fibre model's geometry.
FiberState calcRigidTendonFiberState(const FiberGeometry& m, double pathLength,
                                     double lengtheningSpeed);
/// Compliant-tendon static equilibrium at activation `a` in [0, 1] (see the file comment).
FiberState calcEquilibriumFiberState(const HillMuscleSpec& m, double pathLength,
                                     double lengtheningSpeed, double activation);
/// The fibre state of the muscle's own tendon mode (`m.tendon`).
FiberState calcFiberState(const HillMuscleSpec& m, double pathLength, double lengtheningSpeed,
                          double activation);

/// Active fibre force along the tendon, F0 a fL fV cos(alpha), N, at `fiber`.
double calcActiveForceAlongTendon(const HillMuscleSpec& m, const FiberState& fiber,
                                  double activation);
/// Passive fibre force along the tendon, F0 fPE cos(alpha), N.
double calcPassiveForceAlongTendon(const HillMuscleSpec& m, const FiberState& fiber);
/// The maximum attainable force at the current state as OpenSim's static optimization defines
/// it (calcInextensibleTendonActiveFiberForce at a = 1): rigid-tendon kinematics whatever the
/// tendon mode, F0 fL fV cos(alpha), N.
double calcMaxActiveForce(const HillMuscleSpec& m, double pathLength, double lengtheningSpeed);
/// Musculotendon tension at activation `a`, N: rigid F0 (a fL fV + fPE) cos(alpha); compliant
/// F0 fT(eps) at the equilibrium fibre state.
double calcTension(const HillMuscleSpec& m, double pathLength, double lengtheningSpeed,
                   double activation);

}  // namespace handexo
