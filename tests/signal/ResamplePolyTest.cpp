// resample_poly against scipy.signal.resample_poly (tests/data/signal), and on a sine.

#include <gtest/gtest.h>

#include "SignalTestUtil.h"
#include "handexo/signal/ResamplePoly.h"

using namespace handexo::signal;
using handexo::signal::test::reference;
using handexo::signal::test::relativeError;

// The issue asks for 1e-9; the sums differ from scipy's only in rounding (~1e-15).
TEST(ResamplePoly, EqualsScipy) {
    const std::vector<double> x = reference("resample_in.csv").column("x");
    const auto y = resamplePoly(x, 7, 40);
    const auto ref = reference("resample_7_40.csv").column("y");
    ASSERT_EQ(y.size(), ref.size());  // ceil(2001 * 7 / 40) = 351
    EXPECT_EQ(y.size(), 351u);
    EXPECT_LT(relativeError(y, ref), 1e-13);
    // 350 / 2000 reduces to 7 / 40
    EXPECT_LT(relativeError(resamplePoly(x, 350, 2000), ref), 1e-15);

    const std::vector<double> head(x.begin(), x.begin() + 301);
    const auto up = resamplePoly(head, 3, 2);
    const auto refUp = reference("resample_3_2.csv").column("y");
    ASSERT_EQ(up.size(), refUp.size());
    EXPECT_LT(relativeError(up, refUp), 1e-13);

    const std::vector<double> h500(x.begin(), x.begin() + 500);
    const auto odd = resamplePoly(h500, 350, 155);
    const auto refOdd = reference("resample_350_155.csv").column("y");
    ASSERT_EQ(odd.size(), refOdd.size());
    EXPECT_LT(relativeError(odd, refOdd), 1e-13);
}

TEST(ResamplePoly, SlowSineComesOutAsTheSameSine) {
    // 3 Hz sampled at 2000 Hz, resampled to 350 Hz: sample k at k / 350 s
    std::vector<double> x;
    for (int n = 0; n < 4000; ++n) x.push_back(std::sin(2 * M_PI * 3 * n / 2000.0));
    const auto y = resamplePoly(x, 7, 40);
    ASSERT_EQ(y.size(), 700u);
    for (std::size_t k = 50; k < 650; ++k)
        EXPECT_NEAR(y[k], std::sin(2 * M_PI * 3 * k / 350.0), 2e-3) << k;
}

TEST(ResamplePoly, KaiserWindowAndFir) {
    EXPECT_NEAR(besselI0(0), 1, 1e-16);
    EXPECT_NEAR(besselI0(5), 27.239871823604442, 1e-12);  // tabulated I0(5)
    const auto w = kaiserWindow(11, 5.0);
    EXPECT_NEAR(w[5], 1, 1e-16);
    EXPECT_NEAR(w[0], 1 / besselI0(5), 1e-16);
    EXPECT_NEAR(w[2], w[8], 1e-16);
    const auto h = firwinKaiser(81, 0.25, 5.0);
    double sum = 0;
    for (double v : h) sum += v;
    EXPECT_NEAR(sum, 1, 1e-14);  // unit gain at DC
    EXPECT_THROW(resamplePoly({1.0, 2.0}, 0, 1), std::invalid_argument);
}
