#include <gtest/gtest.h>

#include <cmath>

#include "handexo/studies/Trajectory.h"

using namespace handexo;

namespace {
// central differences of a trajectory's value and velocity
void expectConsistentDerivatives(const Trajectory& q, double t, double tolerance) {
    const double h = 1e-5;
    EXPECT_NEAR(q.velocity(t), (q.value(t + h) - q.value(t - h)) / (2 * h), tolerance) << t;
    EXPECT_NEAR(q.acceleration(t), (q.velocity(t + h) - q.velocity(t - h)) / (2 * h), tolerance)
        << t;
}
}  // namespace

TEST(RaisedCosine, ClosesAndOpensSymmetrically) {
    const double A = 25 * M_PI / 180;
    const RaisedCosineTrajectory q(A, 1.5, 2);
    EXPECT_DOUBLE_EQ(q.value(0), 0);
    EXPECT_NEAR(q.value(0.75), A, 1e-15);
    EXPECT_NEAR(q.value(1.5), 0, 1e-15);
    EXPECT_NEAR(q.value(0.3), q.value(1.2), 1e-15);  // symmetric about the peak
    EXPECT_NEAR(q.value(0.3), q.value(1.8), 1e-15);  // repeats
    EXPECT_DOUBLE_EQ(q.value(3.5), 0);               // after the cycles
    for (double t : {0.1, 0.6, 0.75, 1.4, 2.2}) expectConsistentDerivatives(q, t, 1e-6);
    EXPECT_NEAR(q.velocity(0.375), A / 2 * 2 * M_PI / 1.5, 1e-12);  // the peak speed
}

TEST(Spline, InterpolatesWithC2ContinuityAndNaturalEnds) {
    std::vector<double> t, y;
    for (int i = 0; i <= 30; ++i) {
        t.push_back(0.1 * i + 0.01 * (i % 3));  // uneven knots
        y.push_back(std::sin(t.back()));
    }
    const SplineTrajectory s(t, y);
    for (std::size_t i = 0; i < t.size(); ++i) EXPECT_NEAR(s.value(t[i]), y[i], 1e-14);
    EXPECT_NEAR(s.acceleration(t.front()), 0, 1e-12);
    EXPECT_NEAR(s.acceleration(t.back()), 0, 1e-12);
    for (double x : {0.35, 1.234, 2.5}) {
        EXPECT_NEAR(s.value(x), std::sin(x), 1e-4);
        expectConsistentDerivatives(s, x, 1e-5);
    }
    // continuity of q' and q'' across a knot
    const double k = t[10], e = 1e-9;
    EXPECT_NEAR(s.velocity(k - e), s.velocity(k + e), 1e-7);
    EXPECT_NEAR(s.acceleration(k - e), s.acceleration(k + e), 1e-6);
}

TEST(Spline, RejectsBadSamples) {
    EXPECT_THROW(SplineTrajectory({0}, {1}), std::invalid_argument);
    EXPECT_THROW(SplineTrajectory({0, 1, 1}, {1, 2, 3}), std::invalid_argument);
    EXPECT_THROW(SplineTrajectory({0, 1}, {1}), std::invalid_argument);
}
