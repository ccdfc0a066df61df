// find_peaks: scipy's choices on a noisy signal, flat tops and the distance rule.

#include <gtest/gtest.h>

#include "SignalTestUtil.h"
#include "handexo/signal/Peaks.h"

using namespace handexo::signal;
using handexo::signal::test::reference;

TEST(Peaks, EqualsScipyWithDistanceAndProminence) {
    const auto x = reference("peaks_x.csv").column("x");
    const auto expected = reference("peaks_idx.csv").column("index");
    const auto peaks = findPeaks(x, 100, 0.8);
    ASSERT_EQ(peaks.size(), expected.size());
    for (std::size_t i = 0; i < peaks.size(); ++i) EXPECT_EQ(double(peaks[i]), expected[i]);
}

TEST(Peaks, FlatTopsEndsAndProminence) {
    //                      0  1  2  3  4  5  6  7  8  9
    const std::vector<double> x{5, 1, 3, 3, 3, 0, 2, 1.5, 1.8, 0};
    // no peak at the ends; the middle of a flat top; small bumps
    EXPECT_EQ(findPeaks(x), (std::vector<std::size_t>{3, 6, 8}));
    const auto p = peakProminences(x, {3, 6, 8});
    EXPECT_DOUBLE_EQ(p[0], 2);    // down to 1 on the left (5 is higher), 0 on the right
    EXPECT_DOUBLE_EQ(p[1], 2);    // 0 each side before a higher sample
    EXPECT_DOUBLE_EQ(p[2], 0.3);  // 1.5 on the left before the higher 2
    EXPECT_EQ(findPeaks(x, 1, 1.0), (std::vector<std::size_t>{3, 6}));
    // within 4 samples of the higher peak at 3, the one at 6 goes
    EXPECT_EQ(findPeaks(x, 4, 0), (std::vector<std::size_t>{3, 8}));
}
