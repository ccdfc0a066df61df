#include "handexo/muscles/MuscleFiber.h"

#include <algorithm>
#include <cmath>

namespace handexo {

namespace {

bool isCompliant(const HillMuscleSpec& m) {
    return m.tendon == HillMuscleSpec::kCompliant;
}

template <class M>
double pennationHeight(const M& m) {
    return m.optimal_fiber_length * std::sin(m.pennation_angle);
}

// fibre state from the fibre's projection x on the tendon line and the tendon length
template <class M>
FiberState fiberFromProjection(const M& m, double x, double tendonLength) {
    const double h = pennationHeight(m);
    FiberState f;
    f.fiberLength = std::sqrt(h * h + x * x);
    f.normalizedFiberLength = f.fiberLength / m.optimal_fiber_length;
    // a fibre of zero length (no pennation, slack path) carries nothing along the tendon
    f.cosPennation = f.fiberLength > 0 ? x / f.fiberLength : 0.0;
    f.pennationAngle = f.fiberLength > 0 ? std::atan2(h, x) : M_PI / 2;
    f.tendonLength = tendonLength;
    f.tendonStrain = tendonLength / m.tendon_slack_length - 1.0;
    return f;
}

template <class M>
void setFiberVelocity(const M& m, FiberState& f, double fiberVelocity) {
    f.fiberVelocity = fiberVelocity;
    f.normalizedFiberVelocity =
        fiberVelocity / (m.optimal_fiber_length * m.max_contraction_velocity);
}

// normalised fibre force along the tendon minus tendon force, at zero fibre velocity
double equilibriumResidual(const HillMuscleSpec& m, double pathLength, double x, double a) {
    const FiberState f = fiberFromProjection(m, x, pathLength - x);
    const double fibre = (a * calcActiveForceLength(f.normalizedFiberLength, m) +
                          calcPassiveForceLength(f.normalizedFiberLength, m)) *
                         f.cosPennation;
    return fibre - calcTendonForceLength(f.tendonStrain, m);
}

// the fibre projection x in [0, L - l_ts] where the residual changes sign (least tendon stretch)
double solveEquilibriumProjection(const HillMuscleSpec& m, double pathLength, double a) {
    const double xSlack = pathLength - m.tendon_slack_length;
    if (xSlack <= 0) return 0;  // the tendon cannot be stretched: no force, fibre folded away
    double hi = xSlack;         // tendon at slack length: residual >= 0
    if (equilibriumResidual(m, pathLength, hi, a) <= 0) return hi;
    const double step = m.tendon_slack_length * m.fmax_tendon_strain / 16.0;
    double lo = std::max(0.0, hi - step);
    while (lo > 0 && equilibriumResidual(m, pathLength, lo, a) > 0) {
        hi = lo;
        lo = std::max(0.0, lo - step);
    }
    // at x = 0 the fibre is perpendicular to the tendon and the residual is -fT < 0
    for (int i = 0; i < 200 && hi - lo > 1e-16 * (1.0 + hi); ++i) {
        const double mid = 0.5 * (lo + hi);
        if (equilibriumResidual(m, pathLength, mid, a) > 0) {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    return 0.5 * (lo + hi);
}

template <class M>
FiberState rigidTendonFiberState(const M& m, double pathLength, double lengtheningSpeed) {
    const double x = pathLength - m.tendon_slack_length;
    FiberState f = fiberFromProjection(m, std::max(0.0, x), m.tendon_slack_length);
    f.tendonStrain = 0;
    f.slack = x < 0;
    setFiberVelocity(m, f, lengtheningSpeed * f.cosPennation);
    return f;
}

}  // namespace

FiberState calcRigidTendonFiberState(const HillMuscleSpec& m, double pathLength,
                                     double lengtheningSpeed) {
    return rigidTendonFiberState(m, pathLength, lengtheningSpeed);
}

FiberState calcRigidTendonFiberState(const FiberGeometry& m, double pathLength,
                                     double lengtheningSpeed) {
    return rigidTendonFiberState(m, pathLength, lengtheningSpeed);
}

FiberState calcEquilibriumFiberState(const HillMuscleSpec& m, double pathLength,
                                     double lengtheningSpeed, double activation) {
    const double x = solveEquilibriumProjection(m, pathLength, activation);
    FiberState f = fiberFromProjection(m, x, pathLength - x);
    f.slack = pathLength < m.tendon_slack_length;
    // quasi-static fibre velocity from the change of the equilibrium with the path length
    const double delta = 1e-7;
    const double ahead =
        fiberFromProjection(m, solveEquilibriumProjection(m, pathLength + delta, activation), 0)
            .fiberLength;
    const double behind =
        fiberFromProjection(m, solveEquilibriumProjection(m, pathLength - delta, activation), 0)
            .fiberLength;
    setFiberVelocity(m, f, (ahead - behind) / (2 * delta) * lengtheningSpeed);
    return f;
}

FiberState calcFiberState(const HillMuscleSpec& m, double pathLength, double lengtheningSpeed,
                          double activation) {
    return isCompliant(m) ? calcEquilibriumFiberState(m, pathLength, lengtheningSpeed, activation)
                          : calcRigidTendonFiberState(m, pathLength, lengtheningSpeed);
}

double calcActiveForceAlongTendon(const HillMuscleSpec& m, const FiberState& fiber,
                                  double activation) {
    return m.max_isometric_force * activation *
           calcActiveForceLength(fiber.normalizedFiberLength, m) *
           calcForceVelocity(fiber.normalizedFiberVelocity, activation, m) * fiber.cosPennation;
}

double calcPassiveForceAlongTendon(const HillMuscleSpec& m, const FiberState& fiber) {
    return m.max_isometric_force * calcPassiveForceLength(fiber.normalizedFiberLength, m) *
           fiber.cosPennation;
}

double calcMaxActiveForce(const HillMuscleSpec& m, double pathLength, double lengtheningSpeed) {
    return calcActiveForceAlongTendon(m, calcRigidTendonFiberState(m, pathLength, lengtheningSpeed),
                                      1.0);
}

double calcTension(const HillMuscleSpec& m, double pathLength, double lengtheningSpeed,
                   double activation) {
    if (isCompliant(m)) {
        const FiberState f = calcEquilibriumFiberState(m, pathLength, lengtheningSpeed, activation);
        return m.max_isometric_force * calcTendonForceLength(f.tendonStrain, m);
    }
    const FiberState f = calcRigidTendonFiberState(m, pathLength, lengtheningSpeed);
    return calcActiveForceAlongTendon(m, f, activation) + calcPassiveForceAlongTendon(m, f);
}

}  // namespace handexo
