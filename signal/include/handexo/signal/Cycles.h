#pragma once
/// \file
/// Cutting a periodic recording into cycles and averaging them: each cycle runs from one
/// full-extension instant to the next, is time-normalised to a fixed number of points (phase 0 to
/// 100 %), and the kept cycles give a mean and a standard deviation per point.

#include <cstddef>
#include <vector>

namespace handexo::signal {

struct CycleSplit {
    /// cycle k runs from sample bounds[k] to sample bounds[k + 1] (both included)
    std::vector<std::size_t> bounds;
    std::vector<double> durations;  ///< s, one per cycle
    std::vector<char> kept;         ///< 1 when the cycle is used for the statistics
    std::size_t keptCount() const;
    std::size_t rejectedCount() const { return kept.size() - keptCount(); }
    /// mean duration of the kept cycles, s (0 when none is kept)
    double meanKeptDuration() const;
};

/// Cycles between consecutive `starts` (sample indices into t, ascending). A cycle is rejected
/// when its duration differs from the median cycle duration by more than `maxDeviation` times the
/// median (e.g. 0.3: a missed or doubled beat).
CycleSplit splitCycles(const std::vector<double>& t, const std::vector<std::size_t>& starts,
                       double maxDeviation);

/// x over samples [begin, end] resampled linearly at `points` equally spaced instants from t[begin]
/// to t[end] (phase 0 to 100 %).
std::vector<double> normaliseCycle(const std::vector<double>& t, const std::vector<double>& x,
                                   std::size_t begin, std::size_t end, int points);

struct CycleStatistics {
    std::vector<double> mean;
    std::vector<double> std;  ///< sample standard deviation (n - 1), 0 for a single cycle
};

/// Point-by-point mean and standard deviation of equally long cycles (at least one).
CycleStatistics cycleStatistics(const std::vector<std::vector<double>>& cycles);

}  // namespace handexo::signal
