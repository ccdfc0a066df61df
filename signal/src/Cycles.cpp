#include "handexo/signal/Cycles.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "handexo/signal/Interpolation.h"

namespace handexo::signal {

std::size_t CycleSplit::keptCount() const {
    return static_cast<std::size_t>(std::count(kept.begin(), kept.end(), 1));
}

double CycleSplit::meanKeptDuration() const {
    double sum = 0;
    std::size_t n = 0;
    for (std::size_t k = 0; k < durations.size(); ++k)
        if (kept[k]) {
            sum += durations[k];
            ++n;
        }
    return n ? sum / n : 0.0;
}

CycleSplit splitCycles(const std::vector<double>& t, const std::vector<std::size_t>& starts,
                       double maxDeviation) {
    CycleSplit split;
    if (starts.size() < 2) return split;
    split.bounds = starts;
    for (std::size_t k = 0; k + 1 < starts.size(); ++k)
        split.durations.push_back(t.at(starts[k + 1]) - t.at(starts[k]));
    std::vector<double> sorted = split.durations;
    std::sort(sorted.begin(), sorted.end());
    const std::size_t n = sorted.size();
    const double median = n % 2 ? sorted[n / 2] : 0.5 * (sorted[n / 2 - 1] + sorted[n / 2]);
    for (double d : split.durations)
        split.kept.push_back(std::abs(d - median) <= maxDeviation * median ? 1 : 0);
    return split;
}

std::vector<double> normaliseCycle(const std::vector<double>& t, const std::vector<double>& x,
                                   std::size_t begin, std::size_t end, int points) {
    if (end <= begin || end >= t.size() || points < 2)
        throw std::invalid_argument("normaliseCycle: bad cycle bounds or point count");
    const std::vector<double> tc(t.begin() + begin, t.begin() + end + 1),
        xc(x.begin() + begin, x.begin() + end + 1);
    std::vector<double> q(points);
    for (int i = 0; i < points; ++i)
        q[i] = tc.front() + (tc.back() - tc.front()) * i / double(points - 1);
    q.back() = tc.back();
    return interpolateLinear(tc, xc, q);
}

CycleStatistics cycleStatistics(const std::vector<std::vector<double>>& cycles) {
    if (cycles.empty()) throw std::invalid_argument("cycleStatistics: no cycles");
    const std::size_t points = cycles.front().size(), n = cycles.size();
    CycleStatistics s;
    s.mean.assign(points, 0.0);
    s.std.assign(points, 0.0);
    for (const auto& c : cycles) {
        if (c.size() != points) throw std::invalid_argument("cycleStatistics: unequal cycles");
        for (std::size_t i = 0; i < points; ++i) s.mean[i] += c[i] / n;
    }
    if (n > 1) {
        for (std::size_t i = 0; i < points; ++i) {
            double ss = 0;
            for (const auto& c : cycles) ss += (c[i] - s.mean[i]) * (c[i] - s.mean[i]);
            s.std[i] = std::sqrt(ss / (n - 1));
        }
    }
    return s;
}

}  // namespace handexo::signal
