#include "handexo/signal/LinearFilter.h"

#include <Eigen/Dense>
#include <stdexcept>

namespace handexo::signal {

namespace {

// b and a of equal length, a[0] = 1
void normalised(const TransferFunction& f, std::vector<double>& b, std::vector<double>& a) {
    if (f.a.empty() || f.a[0] == 0.0) throw std::invalid_argument("lfilter: a[0] must not be 0");
    const std::size_t n = std::max(f.a.size(), f.b.size());
    b.assign(n, 0.0);
    a.assign(n, 0.0);
    for (std::size_t i = 0; i < f.b.size(); ++i) b[i] = f.b[i] / f.a[0];
    for (std::size_t i = 0; i < f.a.size(); ++i) a[i] = f.a[i] / f.a[0];
}

}  // namespace

std::vector<double> lfilter(const TransferFunction& filter, const std::vector<double>& x,
                            const std::vector<double>& zi, std::vector<double>* zf) {
    std::vector<double> b, a;
    normalised(filter, b, a);
    const std::size_t states = b.size() - 1;
    std::vector<double> z(states, 0.0);
    if (!zi.empty()) {
        if (zi.size() != states)
            throw std::invalid_argument("lfilter: zi must hold one value per state");
        z = zi;
    }
    std::vector<double> y(x.size());
    for (std::size_t n = 0; n < x.size(); ++n) {
        const double xn = x[n];
        if (states == 0) {
            y[n] = b[0] * xn;
            continue;
        }
        const double yn = z[0] + b[0] * xn;
        for (std::size_t j = 0; j + 1 < states; ++j)
            z[j] = z[j + 1] + xn * b[j + 1] - yn * a[j + 1];
        z[states - 1] = xn * b[states] - yn * a[states];
        y[n] = yn;
    }
    if (zf) *zf = z;
    return y;
}

std::vector<double> lfilterZi(const TransferFunction& filter) {
    std::vector<double> b, a;
    normalised(filter, b, a);
    const int n = static_cast<int>(b.size()) - 1;
    if (n == 0) return {};
    // I - companion(a)^T: the companion matrix has -a[1:] in its first row, ones below the diagonal
    Eigen::MatrixXd m = Eigen::MatrixXd::Identity(n, n);
    for (int i = 0; i < n; ++i) m(i, 0) += a[i + 1];
    for (int i = 0; i + 1 < n; ++i) m(i, i + 1) -= 1.0;
    Eigen::VectorXd rhs(n);
    for (int i = 0; i < n; ++i) rhs(i) = b[i + 1] - a[i + 1] * b[0];
    const Eigen::VectorXd zi = m.partialPivLu().solve(rhs);
    return std::vector<double>(zi.data(), zi.data() + n);
}

}  // namespace handexo::signal
