// De Groote et al. 2016's curves: the points the paper's curves pass through, agreement with the
// supplement's rounded constants, derivatives by central differences, the inverse.

#include <gtest/gtest.h>

#include <cmath>

#include "handexo/muscles/DeGrooteCurves.h"

namespace handexo::degroote {
namespace {

// the supplement's rounded constants (De Groote et al. 2016, supplementary material S1)
double supplementActiveForceLength(double l) {
    const double b[3][4] = {
        {0.815, 1.055, 0.162, 0.063}, {0.433, 0.717, -0.030, 0.200}, {0.100, 1.000, 0.354, 0.0}};
    double f = 0;
    for (const auto& g : b) {
        const double w = g[2] + g[3] * l;
        f += g[0] * std::exp(-0.5 * (l - g[1]) * (l - g[1]) / (w * w));
    }
    return f;
}
double supplementForceVelocity(double v) {
    return -0.318 * std::asinh(-8.149 * v - 0.374) + 0.886;
}

// central difference of f at x
template <class F>
double centralDifference(F f, double x, double h = 1e-6) {
    return (f(x + h) - f(x - h)) / (2 * h);
}

TEST(DeGrooteCurves, PassThroughThePublishedPoints) {
    // isometric at the optimal length: fL(1) = 1, fV(0) = 1
    EXPECT_NEAR(calcActiveForceLength(1.0), 1.0, 1e-12);
    EXPECT_NEAR(calcForceVelocity(0.0), 1.0, 1e-12);
    // no force at the maximum shortening speed; about 1.79 F0 at the maximum lengthening speed
    EXPECT_NEAR(calcForceVelocity(-1.0), 0.0, 1e-12);
    EXPECT_NEAR(calcForceVelocity(1.0), 1.794, 5e-4);
    // the passive curve is 0 at l~ = 0.2 and F0 at 1 + e0
    EXPECT_NEAR(calcPassiveForceLength(0.2), 0.0, 1e-15);
    EXPECT_NEAR(calcPassiveForceLength(1.6), 1.0, 1e-12);
    EXPECT_NEAR(calcPassiveForceLength(1.5, 0.5), 1.0, 1e-12);
    // the tendon is slack at l_ts and carries F0 at 4.9 % strain
    const double kT = calcTendonStiffness();
    EXPECT_NEAR(kT, std::log(6.0) / 0.049, 1e-12);
    EXPECT_NEAR(calcTendonForceLength(1.0, kT), 0.0, 1e-15);
    EXPECT_NEAR(calcTendonForceLength(1.049, kT), 1.0, 1e-12);
    // the supplement's kT = 35 is within the rounding of the strain (1 at 5.1 %)
    EXPECT_NEAR(std::log(6.0) / 35 - 0.049, 0.0022, 1e-4);
}

TEST(DeGrooteCurves, AgreeWithTheSupplementsRoundedConstants) {
    // the full-precision active curve differs from the rounded one by < 0.003 F0 over
    // l~ in [0.4, 1.6]; the force-velocity curve by < 0.013 F0 (the rounding of d1, d4)
    for (double l = 0.4; l <= 1.6; l += 0.01)
        EXPECT_NEAR(calcActiveForceLength(l), supplementActiveForceLength(l), 3e-3) << l;
    for (double v = -1; v <= 1; v += 0.01)
        EXPECT_NEAR(calcForceVelocity(v), supplementForceVelocity(v), 1.3e-2) << v;
    // the plateau and the ascending limb at 0.5 l_opt (about 0.05 F0)
    EXPECT_NEAR(calcActiveForceLength(0.5), 0.054, 1e-3);
}

TEST(DeGrooteCurves, DerivativesMatchCentralDifferences) {
    for (double l = 0.3; l <= 1.8; l += 0.05) {
        EXPECT_NEAR(calcActiveForceLengthDerivative(l),
                    centralDifference([](double x) { return calcActiveForceLength(x); }, l), 1e-7)
            << l;
        EXPECT_NEAR(calcPassiveForceLengthDerivative(l, 0.6),
                    centralDifference([](double x) { return calcPassiveForceLength(x, 0.6); }, l),
                    1e-7)
            << l;
    }
    for (double v = -1.2; v <= 1.2; v += 0.05)
        EXPECT_NEAR(calcForceVelocityDerivative(v),
                    centralDifference([](double x) { return calcForceVelocity(x); }, v), 1e-7)
            << v;
    const double kT = calcTendonStiffness();
    for (double lT = 0.98; lT <= 1.06; lT += 0.005)
        EXPECT_NEAR(
            calcTendonForceLengthDerivative(lT, kT),
            centralDifference([kT](double x) { return calcTendonForceLength(x, kT); }, lT, 1e-7),
            1e-5 * calcTendonForceLengthDerivative(lT, kT))
            << lT;
}

TEST(DeGrooteCurves, ForceVelocityInverseRoundTrips) {
    for (double v = -1.0; v <= 1.0; v += 0.1)
        EXPECT_NEAR(calcForceVelocityInverse(calcForceVelocity(v)), v, 1e-12) << v;
    // increasing: more force the faster the fibre lengthens
    for (double v = -1.0; v < 1.0; v += 0.1)
        EXPECT_GT(calcForceVelocity(v + 0.1), calcForceVelocity(v));
}

}  // namespace
}  // namespace handexo::degroote
