// Butterworth design: coefficients as scipy.signal.butter (tests/data/signal/butter.csv), and
// the defining properties of the response.

#include <gtest/gtest.h>

#include "SignalTestUtil.h"
#include "handexo/signal/Butterworth.h"

using namespace handexo::signal;
using handexo::signal::test::reference;
using handexo::signal::test::relativeError;

namespace {

TransferFunction design(const handexo::Table& t, std::size_t row) {
    const int kind = int(t.at(row, 0)), order = int(t.at(row, 1));
    const FilterType types[] = {FilterType::LowPass, FilterType::HighPass, FilterType::BandPass};
    std::vector<double> edges{t.at(row, 2)};
    if (kind == 2) edges.push_back(t.at(row, 3));
    return butter(order, edges, types[kind]);
}

}  // namespace

TEST(Butterworth, CoefficientsEqualScipys) {
    const handexo::Table t = reference("butter.csv");
    ASSERT_GE(t.rowCount(), 16u);
    for (std::size_t row = 0; row < t.rowCount(); ++row) {
        const TransferFunction f = design(t, row);
        const std::size_t n = std::size_t(t.at(row, 4));
        std::vector<double> b, a;
        for (std::size_t i = 0; i < n; ++i) {
            b.push_back(t.at(row, 5 + i));
            a.push_back(t.at(row, 22 + i));
        }
        ASSERT_EQ(f.b.size(), n) << "row " << row;
        ASSERT_EQ(f.a.size(), n) << "row " << row;
        EXPECT_LT(relativeError(f.b, b), 1e-12) << "row " << row;
        EXPECT_LT(relativeError(f.a, a), 1e-12) << "row " << row;
    }
}

TEST(Butterworth, KnownSecondOrderDesign) {
    // butter(2, 0.5), tabulated: b = 0.2929 0.5858 0.2929 = (1 2 1) (2 - sqrt 2) / 2,
    // a = 1 0 0.1716 (poles at +-i (sqrt 2 - 1))
    const TransferFunction f = butter(2, {0.5}, FilterType::LowPass);
    const double g = (2 - std::sqrt(2.0)) / 2;
    EXPECT_NEAR(f.b[0], g, 1e-15);
    EXPECT_NEAR(f.b[1], 2 * g, 1e-15);
    EXPECT_NEAR(f.b[2], g, 1e-15);
    EXPECT_NEAR(f.a[1], 0, 1e-15);
    EXPECT_NEAR(f.a[2], 3 - 2 * std::sqrt(2.0), 1e-15);
}

TEST(Butterworth, HalfPowerAtTheCutoffAndUnitGainInThePassband) {
    // In transfer-function form the coefficients lose digits as the order grows and the poles
    // crowd near z = 1 (a low cutoff): the response is exact to ~1e-12 at order 2, ~1e-9 at order
    // 4 with the EMG high-pass at 0.02 Nyquist (scipy's freqz of the same coefficients does no
    // better); higher orders are checked on a well-conditioned design below.
    for (int order : {1, 2, 3, 4}) {
        const double tol = order <= 2 ? 1e-11 : order <= 4 ? 1e-8 : 1e-5;
        const TransferFunction lp = butterHz(order, {8}, 350, FilterType::LowPass);
        EXPECT_NEAR(std::abs(frequencyResponse(lp, 8, 350)), 1 / std::sqrt(2.0), tol);
        EXPECT_NEAR(std::abs(frequencyResponse(lp, 0, 350)), 1, tol);
        EXPECT_NEAR(std::abs(frequencyResponse(lp, 175, 350)), 0, tol);
        const TransferFunction hp = butterHz(order, {20}, 2000, FilterType::HighPass);
        EXPECT_NEAR(std::abs(frequencyResponse(hp, 20, 2000)), 1 / std::sqrt(2.0), tol);
        EXPECT_NEAR(std::abs(frequencyResponse(hp, 1000, 2000)), 1, tol);
        EXPECT_NEAR(std::abs(frequencyResponse(hp, 0, 2000)), 0, tol);
        const TransferFunction bp = butterHz(order, {20, 450}, 2000, FilterType::BandPass);
        EXPECT_NEAR(std::abs(frequencyResponse(bp, 20, 2000)), 1 / std::sqrt(2.0), tol);
        EXPECT_NEAR(std::abs(frequencyResponse(bp, 450, 2000)), 1 / std::sqrt(2.0), tol);
        // unit gain at the (prewarped) geometric centre of the band
        const double w0 = std::sqrt(std::tan(M_PI * 20 / 2000) * std::tan(M_PI * 450 / 2000));
        EXPECT_NEAR(std::abs(frequencyResponse(bp, std::atan(w0) * 2000 / M_PI, 2000)), 1, tol);
    }
}

TEST(Butterworth, HigherOrdersAtAModerateCutoff) {
    for (int order : {5, 6, 8}) {
        const TransferFunction lp = butter(order, {0.25}, FilterType::LowPass);
        EXPECT_NEAR(std::abs(frequencyResponse(lp, 0.25, 2)), 1 / std::sqrt(2.0), 1e-10);
        EXPECT_NEAR(std::abs(frequencyResponse(lp, 0, 2)), 1, 1e-10);
        const TransferFunction hp = butter(order, {0.25}, FilterType::HighPass);
        EXPECT_NEAR(std::abs(frequencyResponse(hp, 0.25, 2)), 1 / std::sqrt(2.0), 1e-10);
        EXPECT_NEAR(std::abs(frequencyResponse(hp, 1, 2)), 1, 1e-10);
    }
}

TEST(Butterworth, MaximallyFlatRollOff) {
    // |H|^2 = 1 / (1 + (tan(pi f/fs) / tan(pi fc/fs))^(2N)) for the bilinear design
    const int order = 4;
    const TransferFunction lp = butterHz(order, {10}, 350, FilterType::LowPass);
    for (double f : {1.0, 5.0, 20.0, 40.0, 100.0}) {
        const double r = std::tan(M_PI * f / 350) / std::tan(M_PI * 10 / 350);
        EXPECT_NEAR(std::norm(frequencyResponse(lp, f, 350)), 1 / (1 + std::pow(r, 2 * order)),
                    1e-10)
            << f;
    }
}

TEST(Butterworth, RejectsBadDesigns) {
    EXPECT_THROW(butter(0, {0.5}, FilterType::LowPass), std::invalid_argument);
    EXPECT_THROW(butter(2, {1.0}, FilterType::LowPass), std::invalid_argument);
    EXPECT_THROW(butter(2, {0.5}, FilterType::BandPass), std::invalid_argument);
    EXPECT_THROW(butter(2, {0.5, 0.2}, FilterType::BandPass), std::invalid_argument);
    EXPECT_THROW(butterHz(4, {500}, 1000, FilterType::LowPass), std::invalid_argument);
}
