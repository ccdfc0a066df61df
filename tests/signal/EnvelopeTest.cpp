// Rectification and the centred moving RMS.

#include <gtest/gtest.h>

#include <cmath>

#include "handexo/signal/Envelope.h"

using namespace handexo::signal;

TEST(Envelope, MovingRmsOfASineIsItsAmplitudeOverRootTwo) {
    // a window of whole periods: 30 samples hold 3 periods of a 35 Hz sine at 350 Hz
    std::vector<double> x;
    for (int n = 0; n < 350; ++n) x.push_back(2.0 * std::sin(2 * M_PI * 35 * n / 350.0 + 0.3));
    const auto y = movingRms(x, 30);
    ASSERT_EQ(y.size(), x.size());
    for (int n = 15; n < 335; ++n) EXPECT_NEAR(y[n], 2.0 / std::sqrt(2.0), 1e-12) << n;
}

TEST(Envelope, WindowIsCentredAndShrinksAtTheEnds) {
    std::vector<double> x{1, 2, 3, 4, 5, 6};
    const auto y = movingRms(x, 4);  // sample i: [i - 2, i + 1]
    auto rms = [&](int lo, int hi) {
        double s = 0;
        for (int i = lo; i <= hi; ++i) s += x[i] * x[i];
        return std::sqrt(s / (hi - lo + 1));
    };
    EXPECT_NEAR(y[0], rms(0, 1), 1e-15);
    EXPECT_NEAR(y[1], rms(0, 2), 1e-15);
    EXPECT_NEAR(y[2], rms(0, 3), 1e-15);
    EXPECT_NEAR(y[3], rms(1, 4), 1e-15);
    EXPECT_NEAR(y[5], rms(3, 5), 1e-15);
    const auto odd = movingRms(x, 3);  // [i - 1, i + 1]
    EXPECT_NEAR(odd[2], rms(1, 3), 1e-15);
    EXPECT_NEAR(odd[5], rms(4, 5), 1e-15);
    EXPECT_THROW(movingRms(x, 0), std::invalid_argument);
}

TEST(Envelope, RectifyIsTheAbsoluteValue) {
    EXPECT_EQ(rectify({-1.5, 0, 2}), (std::vector<double>{1.5, 0, 2}));
}
