#include "handexo/muscles/DeGrooteCurves.h"

#include <cmath>

namespace handexo::degroote {

namespace {
// active force-length: three Gaussian-like terms (b1, b2, b3, b4), the authors' full-precision
// values with b11 adjusted for fL(1) = 1 (the header lists the supplement's rounded ones)
struct Gaussian {
    double b1, b2, b3, b4;
};
constexpr Gaussian kActive[3] = {
    {0.8150671134243542, 1.055033428970575, 0.162384573599574, 0.063303448465465},
    {0.433004984392647, 0.716775413397760, -0.029947116970696, 0.200356847296188},
    {0.1, 1.0, 0.353553390593274, 0.0}};
// passive force-length
constexpr double kPE = 4.0, kMinFiberLength = 0.2;
// force-velocity: d1 and d4 through (-1, 0) and (0, 1)
constexpr double d1 = -0.3211346127989808, d2 = -8.149, d3 = -0.374, d4 = 0.8825327733249912;
// tendon: fT(1) = 0
constexpr double c1 = 0.2, c2 = 1.0, c3 = 0.2;

double passiveOffset(double e0) {
    return std::exp(kPE * (kMinFiberLength - 1.0) / e0);
}
}  // namespace

double calcActiveForceLength(double l) {
    double f = 0;
    for (const Gaussian& g : kActive) {
        const double w = g.b3 + g.b4 * l;
        f += g.b1 * std::exp(-0.5 * (l - g.b2) * (l - g.b2) / (w * w));
    }
    return f;
}

double calcActiveForceLengthDerivative(double l) {
    // d/dl of b1 exp(-u) with u = (l - b2)^2 / (2 w^2), w = b3 + b4 l
    double d = 0;
    for (const Gaussian& g : kActive) {
        const double w = g.b3 + g.b4 * l, x = l - g.b2;
        const double u = 0.5 * x * x / (w * w);
        const double du = x / (w * w) - x * x * g.b4 / (w * w * w);
        d += -g.b1 * std::exp(-u) * du;
    }
    return d;
}

double calcPassiveForceLength(double l, double e0) {
    const double o = passiveOffset(e0);
    return (std::exp(kPE * (l - 1.0) / e0) - o) / (std::exp(kPE) - o);
}

double calcPassiveForceLengthDerivative(double l, double e0) {
    return kPE / e0 * std::exp(kPE * (l - 1.0) / e0) / (std::exp(kPE) - passiveOffset(e0));
}

double calcForceVelocity(double v) {
    const double x = d2 * v + d3;
    return d1 * std::log(x + std::sqrt(x * x + 1.0)) + d4;
}

double calcForceVelocityDerivative(double v) {
    const double x = d2 * v + d3;
    return d1 * d2 / std::sqrt(x * x + 1.0);
}

double calcForceVelocityInverse(double fv) {
    return (std::sinh((fv - d4) / d1) - d3) / d2;
}

double calcTendonStiffness(double strainAtF0) {
    return std::log((1.0 + c3) / c1) / (1.0 + strainAtF0 - c2);
}

double calcTendonForceLength(double lT, double kT) {
    return c1 * std::exp(kT * (lT - c2)) - c3;
}

double calcTendonForceLengthDerivative(double lT, double kT) {
    return c1 * kT * std::exp(kT * (lT - c2));
}

}  // namespace handexo::degroote
