// The Thelen 2003 curves: peaks, zeros, continuity and the force-velocity inverse.

#include <gtest/gtest.h>

#include <cmath>

#include "handexo/muscles/ThelenCurves.h"

namespace handexo {
namespace {

const ThelenParameters kLee;  // the Lee model's legacy set (the defaults)

// one-sided difference quotients of f at x
template <class F>
double leftSlope(F f, double x, double h = 1e-7) {
    return (f(x) - f(x - h)) / h;
}
template <class F>
double rightSlope(F f, double x, double h = 1e-7) {
    return (f(x + h) - f(x)) / h;
}

TEST(ThelenCurves, ActiveForceLengthPeaksAtOptimalLength) {
    EXPECT_DOUBLE_EQ(calcActiveForceLength(1.0, kLee), 1.0);
    for (double d : {0.01, 0.1, 0.3, 0.6}) {
        EXPECT_LT(calcActiveForceLength(1 + d, kLee), 1.0);
        EXPECT_NEAR(calcActiveForceLength(1 + d, kLee), calcActiveForceLength(1 - d, kLee), 1e-15);
    }
    // flat at the peak, falling away on both sides
    auto fL = [](double l) { return calcActiveForceLength(l, kLee); };
    EXPECT_NEAR((fL(1 + 1e-6) - fL(1 - 1e-6)) / 2e-6, 0.0, 1e-9);
    EXPECT_GT(fL(0.9), fL(0.8));
    EXPECT_GT(fL(1.1), fL(1.2));
    // gamma is the curve's width: fL = exp(-1) at l = 1 +- sqrt(gamma)
    EXPECT_NEAR(fL(1 + std::sqrt(kLee.kshape_active)), std::exp(-1.0), 1e-15);
}

TEST(ThelenCurves, PassiveForceIsZeroUpToOptimalLengthAndF0AtItsStrain) {
    for (double l : {0.0, 0.5, 0.9, 1.0}) EXPECT_EQ(calcPassiveForceLength(l, kLee), 0.0);
    EXPECT_NEAR(calcPassiveForceLength(1 + kLee.fmax_muscle_strain, kLee), 1.0, 1e-14);
    // continuous at l = 1 and increasing above it
    EXPECT_NEAR(calcPassiveForceLength(1 + 1e-9, kLee), 0.0, 1e-8);
    double previous = 0;
    for (double l = 1.01; l < 1.8; l += 0.01) {
        const double f = calcPassiveForceLength(l, kLee);
        EXPECT_GT(f, previous);
        previous = f;
    }
}

TEST(ThelenCurves, TendonIsSlackAtOrBelowSlackLengthAndF0AtItsStrain) {
    for (double e : {-0.1, -1e-9, 0.0}) EXPECT_EQ(calcTendonForceLength(e, kLee), 0.0);
    EXPECT_NEAR(calcTendonForceLength(kLee.fmax_tendon_strain, kLee), 1.0, 1e-12);
    EXPECT_NEAR(calcTendonForceLength(1e-12, kLee), 0.0, 1e-9);
}

TEST(ThelenCurves, TendonIsContinuousWithContinuousSlopeAtTheToe) {
    for (double e0 : {0.033, 0.04}) {
        ThelenParameters p;
        p.fmax_tendon_strain = e0;
        const double e3 = std::exp(3.0);
        const double toe = 99 * e0 * e3 / (166 * e3 - 67);
        auto fT = [&](double e) { return calcTendonForceLength(e, p); };
        // the toe ends at the force 0.33 F0, from both sides
        EXPECT_NEAR(fT(toe), 0.33, 1e-12);
        EXPECT_NEAR(fT(toe + 1e-12), fT(toe - 1e-12), 1e-9);
        // C1: the exponential toe meets the linear part with the same slope
        EXPECT_NEAR(leftSlope(fT, toe), rightSlope(fT, toe), 1e-4 * rightSlope(fT, toe));
        // linear above the toe, convex on it
        EXPECT_NEAR(rightSlope(fT, toe * 1.5), rightSlope(fT, toe * 2), 1e-5);
        EXPECT_LT(rightSlope(fT, toe * 0.3), rightSlope(fT, toe * 0.7));
    }
}

TEST(ThelenCurves, ForceVelocityIsOneAtZeroSpeed) {
    for (double a : {0.0, 0.01, 0.3, 1.0}) EXPECT_DOUBLE_EQ(calcForceVelocity(0, a, kLee), 1.0);
}

TEST(ThelenCurves, ForceVelocityIsZeroAtMaximumShorteningSpeed) {
    // at full activation the curve reaches zero force at v = -v_max
    EXPECT_NEAR(calcForceVelocity(-1.0, 1.0, kLee), 0.0, 1e-15);
    // Thelen scales v_max with activation: (0.25 + 0.75 a)
    EXPECT_NEAR(calcForceVelocity(-0.625, 0.5, kLee), 0.0, 1e-15);
}

TEST(ThelenCurves, ForceVelocityIncreasesAndApproachesTheEccentricPlateau) {
    double previous = -1e9;
    for (double v = -2.0; v <= 2.0; v += 0.01) {
        const double f = calcForceVelocity(v, 1.0, kLee);
        EXPECT_GT(f, previous) << "v = " << v;
        previous = f;
    }
    // up to the linear extension, lengthening stays below Flen
    EXPECT_LT(calcForceVelocity(0.05, 1.0, kLee), kLee.flen);
    EXPECT_GT(calcForceVelocity(0.05, 1.0, kLee), 1.0);
}

TEST(ThelenCurves, ForceVelocityMatchesThelensEquationsSixAndSeven) {
    // Thelen 2003 eqs. 6-7 give the normalised velocity of a normalised force F at a fL
    const double a = 0.7, fL = 0.9;
    auto thelenVelocity = [&](double F) {
        const double b = F <= a * fL
                             ? a * fL + F / kLee.af
                             : (2 + 2 / kLee.af) * (a * fL * kLee.flen - F) / (kLee.flen - 1);
        return (0.25 + 0.75 * a) * (F - a * fL) / b;
    };
    for (double F : {0.05, 0.3, 0.6, 0.63, 0.7, 0.9, 1.05}) {
        const double v = thelenVelocity(F);
        EXPECT_NEAR(calcForceVelocity(v, a, kLee), F / (a * fL), 1e-12) << "F = " << F;
    }
}

TEST(ThelenCurves, ForceVelocityInverseRoundTrips) {
    for (double a : {0.05, 0.5, 1.0}) {
        for (double v = -1.5; v <= 1.5; v += 0.05) {
            const double fv = calcForceVelocity(v, a, kLee);
            EXPECT_NEAR(calcForceVelocityInverse(fv, a, kLee), v, 1e-12) << "a " << a << " v " << v;
        }
        for (double fv = -0.2; fv <= 2.0; fv += 0.05)
            EXPECT_NEAR(calcForceVelocity(calcForceVelocityInverse(fv, a, kLee), a, kLee), fv,
                        1e-12);
    }
}

TEST(ThelenCurves, ForceVelocityIsContinuousWhereTheLinearExtensionsStart) {
    auto fV = [](double v) { return calcForceVelocity(v, 1.0, kLee); };
    // concentric junction at v = -1 (zero force)
    EXPECT_NEAR(fV(-1 - 1e-10), fV(-1 + 1e-10), 1e-9);
    EXPECT_NEAR(leftSlope(fV, -1.0), rightSlope(fV, -1.0), 1e-5);
    // eccentric junction at the threshold force
    const double fvT = kLee.fv_linear_extrap_threshold * kLee.flen;
    const double vT = calcForceVelocityInverse(fvT, 1.0, kLee);
    EXPECT_NEAR(fV(vT - 1e-10), fV(vT + 1e-10), 1e-8);
    EXPECT_NEAR(leftSlope(fV, vT, 1e-8), rightSlope(fV, vT, 1e-8), 1e-3 * rightSlope(fV, vT));
}

}  // namespace
}  // namespace handexo
