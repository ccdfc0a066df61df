#pragma once
/// \file
/// The Thelen 2003 muscle curves as OpenSim's Thelen2003Muscle implements them (pure functions).
///
/// \par Theory
/// Normalised quantities: fibre length l~ = l_M / l_opt, fibre velocity v~ = v_M / (l_opt v_max)
/// (lengthening positive), tendon strain eps = l_T / l_ts - 1, forces F~ = F / F0.
///  - active force-length   fL(l~)  = exp(-(l~ - 1)^2 / gamma)
///  - passive force-length  fPE(l~) = (exp(kPE (l~ - 1) / eps0M) - 1) / (exp(kPE) - 1), l~ > 1;
///  else 0
///  - tendon force-strain   fT(eps) = Ftoe / (exp(ktoe) - 1) (exp(ktoe eps / eps_toe) - 1) on the
///    toe (0 < eps <= eps_toe), klin (eps - eps_toe) + Ftoe above it, 0 at or below slack, with
///    ktoe = 3, Ftoe = 0.33, eps_toe = 99 eps0 e^3 / (166 e^3 - 67), klin = 0.67 / (eps0 - eps_toe)
///    (C1 at the toe, fT(eps0) = 1)
///  - force-velocity (Thelen eqs. 6-7) written as the multiplier fV = F~ / (a fL) of the scaled
///    velocity v' = v~ / (0.25 + 0.75 a): shortening fV = (1 + v') / (1 - v' / Af); lengthening
///    fV = (c Flen + Flen - 1) / (Flen - 1 + c) with c = v' (2 + 2 / Af). As in OpenSim the
///    velocity-of-force relation is extended linearly for fV < 0 and for fV > threshold * Flen,
///    so the curve is defined and invertible for every velocity.
///
/// \par Where this differs from OpenSim's Thelen2003Muscle
/// OpenSim evaluates the rigid-tendon multiplier by inverting calcdlceN with Newton's method
/// (calcfvInv, tolerance 1e-6) and returns max(0, fV): for fast shortening, v' < -1, its
/// multiplier is clamped at 0 (calcInextensibleTendonActiveFiberForce, used by static
/// optimization). handexo evaluates the same piecewise curve in closed form (no Newton
/// tolerance), and calcForceVelocity does not clamp: below v' = -1 it continues on the tangent
/// line at fV = 0 (negative fV), so that calcForceVelocityInverse stays its exact inverse. The
/// clamp is applied where OpenSim applies it, to the force: HillMuscle::calcMaxActiveForce
/// returns max(0, F0 fL fV cos(alpha)), so static optimization sees f_max = 0 for v' < -1, as in
/// OpenSim (tested in HillMuscleTest, MaxActiveForceIsClampedAtZeroForFastShortening).
///
/// Source: Thelen, J Biomech Eng 125:70-77 (2003); OpenSim Thelen2003Muscle.cpp (see
/// shared/reference/model-parameters.md section 6.1).

namespace handexo {

/// Curve parameters. The defaults are the legacy set of the Lee et al. 2015 hand model (the
/// `<defaults>` block of its .osim file), not current OpenSim's (0.04, 0.6, 0.45, 5, 0.25, 1.4).
/// Member names follow the XML attributes of HillMuscle.
struct ThelenParameters {
    double fmax_tendon_strain = 0.033;     ///< eps0: tendon strain at F0 (-)
    double fmax_muscle_strain = 0.6;       ///< eps0M: passive fibre strain at F0 (-)
    double kshape_active = 0.5;            ///< gamma: width of the active force-length curve (-)
    double kshape_passive = 4.0;           ///< kPE: exponential shape of the passive curve (-)
    double af = 0.3;                       ///< Af: force-velocity shape factor (-)
    double flen = 1.8;                     ///< Flen: eccentric force plateau, multiple of F0 (-)
    double max_contraction_velocity = 10;  ///< v_max, optimal fibre lengths per second (1/s)
    double fv_linear_extrap_threshold = 0.95;  ///< eccentric linear extension above this * Flen (-)
};

/// Active force-length multiplier fL at normalised fibre length `l` (peak 1 at l = 1).
double calcActiveForceLength(double l, const ThelenParameters& p);
/// Passive force-length multiplier fPE at normalised fibre length `l` (0 for l <= 1).
double calcPassiveForceLength(double l, const ThelenParameters& p);
/// Normalised tendon force fT at tendon strain `strain` (0 for strain <= 0, 1 at
/// fmax_tendon_strain).
double calcTendonForceLength(double strain, const ThelenParameters& p);
/// Force-velocity multiplier fV = F~/(a fL) at normalised fibre velocity `v` (lengthening
/// positive, in l_opt * v_max) and activation `a` in [0, 1]. fV(0) = 1.
double calcForceVelocity(double v, double activation, const ThelenParameters& p);
/// Inverse of calcForceVelocity: the normalised velocity at which the multiplier is `fv`.
double calcForceVelocityInverse(double fv, double activation, const ThelenParameters& p);

}  // namespace handexo
