// filtfilt against scipy.signal.filtfilt(b, a, x, padtype='odd', padlen=...), both with
// MATLAB's padding 3 * (nfilt - 1) and scipy's default 3 * nfilt; zero phase on a sinusoid.

#include <gtest/gtest.h>

#include "SignalTestUtil.h"
#include "handexo/signal/ZeroPhaseFilter.h"

using namespace handexo::signal;
using handexo::signal::test::reference;
using handexo::signal::test::relativeError;

// The issue asks for 1e-9 relative; the implementation reaches ~1e-12 (measured 1e-12 worst, lp8).
TEST(ZeroPhaseFilter, EqualsScipyWithBothPaddings) {
    const handexo::Table t = reference("filtfilt.csv");
    const std::vector<double>& x = t.column("x");
    const std::vector<std::pair<std::string, TransferFunction>> cases = {
        {"lp4", butter(4, {8.0 / 175}, FilterType::LowPass)},
        {"lp2", butter(2, {0.3}, FilterType::LowPass)},
        {"hp4", butter(4, {0.05}, FilterType::HighPass)},
        {"bp2", butter(2, {0.1, 0.3}, FilterType::BandPass)},
        {"lp8", butter(8, {0.2}, FilterType::LowPass)}};
    for (const auto& [name, f] : cases) {
        EXPECT_LT(relativeError(filtfilt(f, x, matlabPadLength(f)), t.column(name + "_matlab")),
                  1e-11)
            << name;
        EXPECT_LT(relativeError(filtfilt(f, x), t.column(name + "_matlab")), 1e-11) << name;
        EXPECT_LT(relativeError(filtfilt(f, x, scipyPadLength(f)), t.column(name + "_scipy")),
                  1e-11)
            << name;
    }
}

TEST(ZeroPhaseFilter, PadLengths) {
    const TransferFunction lp = butter(4, {0.2}, FilterType::LowPass);
    EXPECT_EQ(matlabPadLength(lp), 12);  // 3 * order
    EXPECT_EQ(scipyPadLength(lp), 15);
    const TransferFunction bp = butter(4, {0.2, 0.4}, FilterType::BandPass);
    EXPECT_EQ(matlabPadLength(bp), 24);
}

TEST(ZeroPhaseFilter, SinusoidKeepsItsPhaseAndLosesGainSquared) {
    const double fs = 350, f0 = 5, fc = 8;
    const TransferFunction lp = butterHz(4, {fc}, fs, FilterType::LowPass);
    std::vector<double> x;
    for (int n = 0; n < 3500; ++n) x.push_back(std::sin(2 * M_PI * f0 * n / fs));
    const std::vector<double> y = filtfilt(lp, x);
    const double gain = std::norm(frequencyResponse(lp, f0, fs));  // |H|^2
    // away from the ends, y = |H|^2 x exactly in phase
    for (int n = 700; n < 2800; ++n) EXPECT_NEAR(y[n], gain * x[n], 1e-9) << n;
}

TEST(ZeroPhaseFilter, LowPassKeepsAConstant) {
    const TransferFunction lp = butter(4, {0.05}, FilterType::LowPass);
    for (double v : filtfilt(lp, std::vector<double>(100, -2.5))) EXPECT_NEAR(v, -2.5, 1e-12);
}

TEST(ZeroPhaseFilter, RejectsASignalShorterThanThePadding) {
    const TransferFunction lp = butter(4, {0.05}, FilterType::LowPass);
    EXPECT_THROW(filtfilt(lp, std::vector<double>(12, 1.0)), std::invalid_argument);
    EXPECT_NO_THROW(filtfilt(lp, std::vector<double>(13, 1.0)));
}
