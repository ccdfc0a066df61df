// Cycle detection on a synthetic noisy signal with known cycle starts, cutting, rejection and
// statistics.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "handexo/signal/Butterworth.h"
#include "handexo/signal/Cycles.h"
#include "handexo/signal/Peaks.h"
#include "handexo/signal/ZeroPhaseFilter.h"

using namespace handexo::signal;

TEST(Cycles, DetectsKnownStartsInNoise) {
    // 12 closing-opening cycles of uneven length (1.3 .. 1.7 s) at 350 Hz, starting at rest (the
    // minimum: full extension), with noise of 5 % of the range and 12-bit quantisation
    const double fs = 350, range = 16;
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> period(1.3, 1.7);
    std::normal_distribution<double> noise(0, 0.05 * range);
    std::vector<double> starts{0.5};
    for (int k = 0; k < 12; ++k) starts.push_back(starts.back() + period(rng));
    std::vector<double> t, x;
    for (int n = 0; n < int((starts.back() + 0.5) * fs); ++n) {
        const double tn = n / fs;
        double q = 0;
        for (std::size_t k = 0; k + 1 < starts.size(); ++k)
            if (tn >= starts[k] && tn < starts[k + 1])
                q = range / 2 *
                    (1 - std::cos(2 * M_PI * (tn - starts[k]) / (starts[k + 1] - starts[k])));
        t.push_back(tn);
        x.push_back(std::round((q + noise(rng)) / 0.088) * 0.088);
    }
    const auto smooth = filtfilt(butterHz(4, {8}, fs, FilterType::LowPass), x);
    std::vector<double> minusX;
    for (double v : smooth) minusX.push_back(-v);
    const auto peaks = findPeaks(minusX, 0.5 * fs, 0.5 * range);
    // the interior starts (not the first and last, which touch the flat rest) within 60 ms (4 %
    // of a cycle): the noise moves the flat bottom of the filtered minimum
    ASSERT_EQ(peaks.size(), starts.size() - 2);
    for (std::size_t k = 0; k < peaks.size(); ++k)
        EXPECT_NEAR(t[peaks[k]], starts[k + 1], 0.06) << k;

    const CycleSplit split = splitCycles(t, peaks, 0.3);
    EXPECT_EQ(split.durations.size(), peaks.size() - 1);
    EXPECT_EQ(split.rejectedCount(), 0u);
    double expected = 0;
    for (std::size_t k = 1; k + 2 < starts.size(); ++k) expected += starts[k + 1] - starts[k];
    EXPECT_NEAR(split.meanKeptDuration(), expected / (starts.size() - 3), 0.01);
}

TEST(Cycles, RejectsCyclesFarFromTheMedianDuration) {
    std::vector<double> t;
    for (int n = 0; n <= 1000; ++n) t.push_back(n * 0.01);
    // cycles of 1.5, 1.5, 3.0 (a missed beat), 1.4, 0.5 s
    const CycleSplit s = splitCycles(t, {0, 150, 300, 600, 740, 790}, 0.3);
    EXPECT_EQ(s.kept, (std::vector<char>{1, 1, 0, 1, 0}));
    EXPECT_EQ(s.keptCount(), 3u);
    EXPECT_NEAR(s.meanKeptDuration(), (1.5 + 1.5 + 1.4) / 3, 1e-12);
    EXPECT_TRUE(splitCycles(t, {5}, 0.3).durations.empty());
}

TEST(Cycles, NormalisationAndStatistics) {
    std::vector<double> t, x;
    for (int n = 0; n <= 200; ++n) {
        t.push_back(n * 0.01);
        x.push_back(n * 0.01 * 2);  // x = 2 t
    }
    const auto c = normaliseCycle(t, x, 50, 150, 101);
    ASSERT_EQ(c.size(), 101u);
    for (int i = 0; i <= 100; ++i) EXPECT_NEAR(c[i], 2 * (0.5 + i * 0.01), 1e-12);
    const auto s = cycleStatistics({{1, 2, 3}, {3, 2, 5}});
    EXPECT_EQ(s.mean, (std::vector<double>{2, 2, 4}));
    EXPECT_NEAR(s.std[0], std::sqrt(2.0), 1e-15);  // sample (n - 1) standard deviation
    EXPECT_EQ(s.std[1], 0);
    EXPECT_EQ(cycleStatistics({{1, 2}}).std, (std::vector<double>{0, 0}));
}
