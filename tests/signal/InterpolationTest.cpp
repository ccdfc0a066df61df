// Uniform grids, linear interpolation of uneven samples, and the derivative.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "handexo/signal/Interpolation.h"

using namespace handexo::signal;

TEST(Interpolation, UnevenSamplesOfALineGiveTheLine) {
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> jitter(-0.002, 0.002);
    std::vector<double> t, x;
    for (int i = 0; i < 300; ++i) {
        t.push_back(i / 155.0 + jitter(rng));
        x.push_back(2.0 - 0.7 * t.back());
    }
    const auto grid = uniformGrid(t.front(), t.back(), 350);
    EXPECT_NEAR(grid[1] - grid[0], 1 / 350.0, 1e-15);
    EXPECT_LE(grid.back(), t.back());
    EXPECT_GT(grid.back() + 1 / 350.0, t.back());
    const auto y = interpolateLinear(t, x, grid);
    for (std::size_t k = 0; k < grid.size(); ++k) EXPECT_NEAR(y[k], 2.0 - 0.7 * grid[k], 1e-12);
}

TEST(Interpolation, EndsHoldAndSizesAreChecked) {
    const auto y = interpolateLinear({0, 1}, {3, 5}, {-1, 0.25, 2});
    EXPECT_EQ(y, (std::vector<double>{3, 3.5, 5}));
    EXPECT_THROW(interpolateLinear({0}, {1}, {0}), std::invalid_argument);
}

TEST(Interpolation, GradientOfAQuadraticIsExactInside) {
    std::vector<double> x;
    const double dt = 0.01;
    for (int i = 0; i < 20; ++i) x.push_back(3 * (i * dt) * (i * dt));
    const auto d = gradient(x, dt);
    for (int i = 1; i < 19; ++i) EXPECT_NEAR(d[i], 6 * i * dt, 1e-12);
}
