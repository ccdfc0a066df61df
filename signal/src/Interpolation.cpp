#include "handexo/signal/Interpolation.h"

#include <cmath>
#include <stdexcept>

namespace handexo::signal {

std::vector<double> uniformGrid(double t0, double t1, double rate) {
    if (!(rate > 0)) throw std::invalid_argument("uniformGrid: rate must be > 0");
    std::vector<double> grid;
    if (!(t1 >= t0)) return grid;
    const long n = static_cast<long>(std::floor((t1 - t0) * rate + 1e-9)) + 1;
    grid.reserve(n);
    for (long k = 0; k < n; ++k) grid.push_back(t0 + k / rate);
    return grid;
}

std::vector<double> interpolateLinear(const std::vector<double>& t, const std::vector<double>& x,
                                      const std::vector<double>& queries) {
    if (t.size() != x.size() || t.size() < 2)
        throw std::invalid_argument("interpolateLinear: need >= 2 samples with one time each");
    std::vector<double> out(queries.size());
    std::size_t i = 0;  // segment [t[i], t[i+1]]
    for (std::size_t q = 0; q < queries.size(); ++q) {
        const double tq = queries[q];
        if (tq <= t.front()) {
            out[q] = x.front();
            continue;
        }
        if (tq >= t.back()) {
            out[q] = x.back();
            continue;
        }
        while (t[i + 1] < tq) ++i;
        const double s = (tq - t[i]) / (t[i + 1] - t[i]);
        out[q] = x[i] + s * (x[i + 1] - x[i]);
    }
    return out;
}

std::vector<double> gradient(const std::vector<double>& x, double dt) {
    const std::size_t n = x.size();
    std::vector<double> d(n, 0.0);
    if (n < 2) return d;
    d[0] = (x[1] - x[0]) / dt;
    d[n - 1] = (x[n - 1] - x[n - 2]) / dt;
    for (std::size_t i = 1; i + 1 < n; ++i) d[i] = (x[i + 1] - x[i - 1]) / (2 * dt);
    return d;
}

}  // namespace handexo::signal
