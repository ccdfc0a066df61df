// lfilter and lfilter_zi: scipy's steady-state initial conditions, and a step response that
// starts settled.

#include <gtest/gtest.h>

#include "SignalTestUtil.h"
#include "handexo/signal/LinearFilter.h"

using namespace handexo::signal;
using handexo::signal::test::reference;
using handexo::signal::test::relativeError;

TEST(LinearFilter, InitialStatesEqualScipys) {
    const handexo::Table t = reference("filtfilt.csv");
    const std::vector<std::pair<std::string, TransferFunction>> cases = {
        {"lp4", butter(4, {8.0 / 175}, FilterType::LowPass)},
        {"lp2", butter(2, {0.3}, FilterType::LowPass)},
        {"hp4", butter(4, {0.05}, FilterType::HighPass)},
        {"bp2", butter(2, {0.1, 0.3}, FilterType::BandPass)},
        {"lp8", butter(8, {0.2}, FilterType::LowPass)}};
    for (const auto& [name, f] : cases) {
        const std::vector<double> zi = lfilterZi(f);
        ASSERT_EQ(int(zi.size()), f.order());
        const auto& ref = t.column(name + "_zi");
        EXPECT_LT(relativeError(zi, std::vector<double>(ref.begin(), ref.begin() + zi.size())),
                  1e-10)
            << name;
    }
}

TEST(LinearFilter, StepFromSteadyStateStaysConstant) {
    const TransferFunction f = butter(4, {0.1}, FilterType::LowPass);
    std::vector<double> zi = lfilterZi(f);
    for (auto& z : zi) z *= 3.0;
    const std::vector<double> y = lfilter(f, std::vector<double>(200, 3.0), zi);
    for (double v : y) EXPECT_NEAR(v, 3.0, 1e-12);
}

TEST(LinearFilter, ImpulseResponseIsTheRecurrence) {
    // y[n] = b0 x[n] + b1 x[n-1] - a1 y[n-1] for a first-order filter
    const TransferFunction f{{0.5, 0.25}, {1.0, -0.5}};
    std::vector<double> x(6, 0.0);
    x[0] = 1;
    std::vector<double> zf;
    const std::vector<double> y = lfilter(f, x, {}, &zf);
    double prev = 0, xprev = 0;
    for (std::size_t n = 0; n < x.size(); ++n) {
        const double expected = 0.5 * x[n] + 0.25 * xprev + 0.5 * prev;
        EXPECT_NEAR(y[n], expected, 1e-15);
        prev = expected;
        xprev = x[n];
    }
    ASSERT_EQ(zf.size(), 1u);
    EXPECT_THROW(lfilter(TransferFunction{{1}, {0}}, x), std::invalid_argument);
}
