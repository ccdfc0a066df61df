#include "handexo/muscles/ThelenCurves.h"

#include <cmath>

namespace handexo {

namespace {
constexpr double kToeShape = 3.0;   // ktoe
constexpr double kToeForce = 0.33;  // Ftoe

// Thelen's velocity scaling with activation: v' = v / (0.25 + 0.75 a)
double velocityScale(double activation) {
    return 0.25 + 0.75 * activation;
}

// scaled velocity v' as a function of fV, Thelen eqs. 6-7 on their own domain
double scaledVelocityOnCurve(double fv, const ThelenParameters& p) {
    if (fv <= 1.0) return (fv - 1.0) / (1.0 + fv / p.af);
    const double c = (fv - 1.0) * (p.flen - 1.0) / (p.flen - fv);
    return c / (2.0 + 2.0 / p.af);
}

// slope dv'/dfV of the curve above (shortening and lengthening branches)
double scaledVelocitySlope(double fv, const ThelenParameters& p) {
    if (fv <= 1.0) {
        const double d = 1.0 + fv / p.af;
        return (1.0 + 1.0 / p.af) / (d * d);
    }
    const double d = p.flen - fv;
    return (p.flen - 1.0) * (p.flen - 1.0) / ((2.0 + 2.0 / p.af) * d * d);
}

double eccentricThreshold(const ThelenParameters& p) {
    return p.fv_linear_extrap_threshold * p.flen;
}
}  // namespace

double calcActiveForceLength(double l, const ThelenParameters& p) {
    const double x = l - 1.0;
    return std::exp(-x * x / p.kshape_active);
}

double calcPassiveForceLength(double l, const ThelenParameters& p) {
    if (l <= 1.0) return 0.0;
    return (std::exp(p.kshape_passive * (l - 1.0) / p.fmax_muscle_strain) - 1.0) /
           (std::exp(p.kshape_passive) - 1.0);
}

double calcTendonForceLength(double strain, const ThelenParameters& p) {
    if (strain <= 0.0) return 0.0;
    const double e3 = std::exp(kToeShape);
    const double toeStrain = 99.0 * p.fmax_tendon_strain * e3 / (166.0 * e3 - 67.0);
    if (strain <= toeStrain)
        return kToeForce / (e3 - 1.0) * (std::exp(kToeShape * strain / toeStrain) - 1.0);
    const double linearStiffness = 0.67 / (p.fmax_tendon_strain - toeStrain);
    return linearStiffness * (strain - toeStrain) + kToeForce;
}

double calcForceVelocity(double v, double activation, const ThelenParameters& p) {
    const double vs = v / velocityScale(activation);
    // concentric: closed form down to fV = 0 (v' = -1), then the tangent line there
    if (vs <= 0.0) {
        if (vs >= -1.0) return (1.0 + vs) / (1.0 - vs / p.af);
        return (vs + 1.0) / scaledVelocitySlope(0.0, p);
    }
    // eccentric: closed form up to the threshold force, then the tangent line there
    const double fvT = eccentricThreshold(p);
    const double vsT = scaledVelocityOnCurve(fvT, p);
    if (vs >= vsT) return fvT + (vs - vsT) / scaledVelocitySlope(fvT, p);
    const double c = vs * (2.0 + 2.0 / p.af);
    return (c * p.flen + p.flen - 1.0) / (p.flen - 1.0 + c);
}

double calcForceVelocityInverse(double fv, double activation, const ThelenParameters& p) {
    double vs;
    const double fvT = eccentricThreshold(p);
    if (fv < 0.0) {
        vs = -1.0 + scaledVelocitySlope(0.0, p) * fv;
    } else if (fv > fvT) {
        vs = scaledVelocityOnCurve(fvT, p) + scaledVelocitySlope(fvT, p) * (fv - fvT);
    } else {
        vs = scaledVelocityOnCurve(fv, p);
    }
    return vs * velocityScale(activation);
}

}  // namespace handexo
