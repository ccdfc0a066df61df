#include "handexo/signal/Peaks.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace handexo::signal {

namespace {

std::vector<std::size_t> localMaxima(const std::vector<double>& x) {
    std::vector<std::size_t> peaks;
    if (x.size() < 3) return peaks;
    const std::size_t last = x.size() - 1;
    std::size_t i = 1;
    while (i < last) {
        if (x[i - 1] < x[i]) {
            std::size_t ahead = i + 1;
            while (ahead < last && x[ahead] == x[i]) ++ahead;
            if (x[ahead] < x[i]) {
                peaks.push_back((i + ahead - 1) / 2);
                i = ahead;
            }
        }
        ++i;
    }
    return peaks;
}

// keeps the highest peaks, dropping lower ones within `distance` samples of a kept one
std::vector<std::size_t> selectByDistance(const std::vector<double>& x,
                                          const std::vector<std::size_t>& peaks, double distance) {
    const long d = static_cast<long>(std::ceil(distance));
    std::vector<std::size_t> order(peaks.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return x[peaks[a]] < x[peaks[b]]; });
    std::vector<char> keep(peaks.size(), 1);
    for (auto it = order.rbegin(); it != order.rend(); ++it) {
        const long j = static_cast<long>(*it);
        if (!keep[j]) continue;
        for (long k = j - 1; k >= 0 && long(peaks[j]) - long(peaks[k]) < d; --k) keep[k] = 0;
        for (long k = j + 1; k < long(peaks.size()) && long(peaks[k]) - long(peaks[j]) < d; ++k)
            keep[k] = 0;
    }
    std::vector<std::size_t> out;
    for (std::size_t i = 0; i < peaks.size(); ++i)
        if (keep[i]) out.push_back(peaks[i]);
    return out;
}

}  // namespace

std::vector<double> peakProminences(const std::vector<double>& x,
                                    const std::vector<std::size_t>& peaks) {
    std::vector<double> prominence;
    for (std::size_t p : peaks) {
        double leftMin = x[p], rightMin = x[p];
        for (long i = long(p); i >= 0 && x[i] <= x[p]; --i) leftMin = std::min(leftMin, x[i]);
        for (std::size_t i = p; i < x.size() && x[i] <= x[p]; ++i)
            rightMin = std::min(rightMin, x[i]);
        prominence.push_back(x[p] - std::max(leftMin, rightMin));
    }
    return prominence;
}

std::vector<std::size_t> findPeaks(const std::vector<double>& x, double minDistance,
                                   double minProminence) {
    std::vector<std::size_t> peaks = localMaxima(x);
    if (minDistance > 1) peaks = selectByDistance(x, peaks, minDistance);
    if (minProminence > 0) {
        const std::vector<double> prominence = peakProminences(x, peaks);
        std::vector<std::size_t> kept;
        for (std::size_t i = 0; i < peaks.size(); ++i)
            if (prominence[i] >= minProminence) kept.push_back(peaks[i]);
        peaks = std::move(kept);
    }
    return peaks;
}

}  // namespace handexo::signal
