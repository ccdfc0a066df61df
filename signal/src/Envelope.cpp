#include "handexo/signal/Envelope.h"

#include <cmath>
#include <stdexcept>

namespace handexo::signal {

std::vector<double> rectify(const std::vector<double>& x) {
    std::vector<double> y(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) y[i] = std::abs(x[i]);
    return y;
}

std::vector<double> movingRms(const std::vector<double>& x, int window) {
    if (window < 1) throw std::invalid_argument("movingRms: window must be >= 1");
    const long n = static_cast<long>(x.size()), before = window / 2, after = window - before - 1;
    // prefix sums of x^2 (long double keeps the differences exact enough for long signals)
    std::vector<long double> prefix(n + 1, 0.0L);
    for (long i = 0; i < n; ++i) prefix[i + 1] = prefix[i] + (long double)x[i] * x[i];
    std::vector<double> y(n);
    for (long i = 0; i < n; ++i) {
        const long lo = std::max(0L, i - before), hi = std::min(n - 1, i + after);
        const long double mean = (prefix[hi + 1] - prefix[lo]) / (hi - lo + 1);
        y[i] = std::sqrt(static_cast<double>(std::max(0.0L, mean)));
    }
    return y;
}

}  // namespace handexo::signal
