#pragma once
/// \file
/// The smooth muscle curves of De Groote et al. 2016 (pure functions), with the constants of
/// OpenSim Moco's DeGrooteFregly2016Muscle.
///
/// \par Theory
/// Normalised quantities as in ThelenCurves.h: fibre length l~ = l_M / l_opt, fibre velocity
/// v~ = v_M / (l_opt v_max) (lengthening positive, in [-1, 1] on the curve's domain), tendon
/// length lT~ = l_T / l_ts, forces F~ = F / F0.
///  - active force-length: the sum of three Gaussian-like curves,
///    fL(l~) = sum_i b1i exp(-(1/2) (l~ - b2i)^2 / (b3i + b4i l~)^2);
///  - passive force-length: fPE(l~) = (exp(kPE (l~ - 1) / e0) - o) / (exp(kPE) - o),
///    o = exp(kPE (l_min - 1) / e0), kPE = 4, l_min = 0.2, e0 (default 0.6) the strain at F0;
///  - force-velocity: fV(v~) = d1 ln(d2 v~ + d3 + sqrt((d2 v~ + d3)^2 + 1)) + d4;
///  - tendon force-length: fT(lT~) = c1 exp(kT (lT~ - c2)) - c3, with
///    kT = ln((1 + c3) / c1) / (1 + eps0 - c2) so that fT(1 + eps0) = 1 (eps0 default 0.049).
///
/// \par Constants, and where they differ from the paper's supplement
/// Source: De Groote, Kinney, Rao, Fregly, Ann Biomed Eng 44:2922-2936 (2016), supplement,
/// whose values are rounded to three decimals (b11 0.815, b21 1.055, b31 0.162, b41 0.063, b12
/// 0.433, b22 0.717, b32 -0.030, b42 0.200, b13 0.100, b23 1.000, b33 0.354, b43 0; d1 -0.318,
/// d2 -8.149, d3 -0.374, d4 0.886; c1 0.200, c2 0.995, c3 0.250, kT 35; kPE 4, e0 0.6). As OpenSim
/// Moco does, handexo takes (i) the b's at the full precision of the authors' code
/// (simtk.org/projects/optcntrlmuscle) with b11 adjusted so that fL(1) = 1; (ii) d1 and d4
/// solved so that fV passes exactly through (-1, 0) and (0, 1) (the supplement's gives 0.012
/// and 1.002 there); (iii) c2 = 1 and c3 = 0.2 so that fT(1) = 0 (the supplement's gives
/// -0.012 at slack); (iv) the passive curve shifted to be 0 at l~ = 0.2 (the supplement's is
/// Thelen's, 0 at l~ = 1 and negative below). The curves are smooth and not clamped: fL > 0
/// everywhere, fPE < 0 below l~ = 0.2, fV < 0 for v~ < -1.

namespace handexo::degroote {

/// Active force-length multiplier fL at normalised fibre length `l` (fL(1) = 1).
double calcActiveForceLength(double l);
/// dfL/dl~.
double calcActiveForceLengthDerivative(double l);
/// Passive force-length multiplier at `l`; `e0` the passive fibre strain at F0 (fPE(1+e0) = 1).
double calcPassiveForceLength(double l, double e0 = 0.6);
/// dfPE/dl~.
double calcPassiveForceLengthDerivative(double l, double e0 = 0.6);
/// Force-velocity multiplier at normalised fibre velocity `v` (lengthening positive).
double calcForceVelocity(double v);
/// dfV/dv~.
double calcForceVelocityDerivative(double v);
/// The normalised velocity at which the multiplier is `fv` (inverse of calcForceVelocity).
double calcForceVelocityInverse(double fv);
/// The tendon stiffness kT that puts fT(1 + strainAtF0) = 1.
double calcTendonStiffness(double strainAtF0 = 0.049);
/// Normalised tendon force at normalised tendon length `lT` = l_T / l_ts; `kT` its stiffness.
double calcTendonForceLength(double lT, double kT);
/// dfT/dlT~.
double calcTendonForceLengthDerivative(double lT, double kT);

}  // namespace handexo::degroote
