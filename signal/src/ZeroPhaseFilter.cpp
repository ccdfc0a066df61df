#include "handexo/signal/ZeroPhaseFilter.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "handexo/signal/LinearFilter.h"

namespace handexo::signal {

int matlabPadLength(const TransferFunction& filter) {
    return 3 * (static_cast<int>(std::max(filter.a.size(), filter.b.size())) - 1);
}

int scipyPadLength(const TransferFunction& filter) {
    return 3 * static_cast<int>(std::max(filter.a.size(), filter.b.size()));
}

std::vector<double> filtfilt(const TransferFunction& filter, const std::vector<double>& x,
                             int padLength) {
    const std::size_t pad = padLength < 0 ? matlabPadLength(filter) : padLength;
    if (x.size() <= pad)
        throw std::invalid_argument("filtfilt: the signal must be longer than the padding (" +
                                    std::to_string(pad) + " samples), got " +
                                    std::to_string(x.size()));
    const std::size_t n = x.size();
    std::vector<double> ext;
    ext.reserve(n + 2 * pad);
    for (std::size_t k = pad; k >= 1; --k) ext.push_back(2 * x[0] - x[k]);
    ext.insert(ext.end(), x.begin(), x.end());
    for (std::size_t k = 1; k <= pad; ++k) ext.push_back(2 * x[n - 1] - x[n - 1 - k]);

    const std::vector<double> zi = lfilterZi(filter);
    auto scaled = [&](double s) {
        std::vector<double> z = zi;
        for (auto& v : z) v *= s;
        return z;
    };
    std::vector<double> y = lfilter(filter, ext, scaled(ext.front()));
    std::reverse(y.begin(), y.end());
    y = lfilter(filter, y, scaled(y.front()));
    std::reverse(y.begin(), y.end());
    return std::vector<double>(y.begin() + pad, y.end() - pad);
}

}  // namespace handexo::signal
