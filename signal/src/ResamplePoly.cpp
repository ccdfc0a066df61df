#include "handexo/signal/ResamplePoly.h"

#include <cmath>
#include <numeric>
#include <stdexcept>

namespace handexo::signal {

double besselI0(double x) {
    // power series sum ((x/2)^k / k!)^2, converging for every x (few dozen terms for |x| < 20)
    const double q = x * x / 4.0;
    double term = 1.0, sum = 1.0;
    for (int k = 1; k < 500; ++k) {
        term *= q / (double(k) * double(k));
        sum += term;
        if (term < sum * 1e-17) break;
    }
    return sum;
}

std::vector<double> kaiserWindow(int length, double beta) {
    if (length < 1) throw std::invalid_argument("kaiserWindow: length must be >= 1");
    if (length == 1) return {1.0};
    std::vector<double> w(length);
    const double alpha = (length - 1) / 2.0, norm = besselI0(beta);
    for (int n = 0; n < length; ++n) {
        const double r = (n - alpha) / alpha;
        w[n] = besselI0(beta * std::sqrt(std::max(0.0, 1.0 - r * r))) / norm;
    }
    return w;
}

std::vector<double> firwinKaiser(int taps, double cutoff, double beta) {
    if (taps < 1) throw std::invalid_argument("firwin: taps must be >= 1");
    if (!(cutoff > 0 && cutoff < 1))
        throw std::invalid_argument("firwin: the cutoff relative to Nyquist must be in (0, 1)");
    const double alpha = 0.5 * (taps - 1);
    const std::vector<double> window = kaiserWindow(taps, beta);
    std::vector<double> h(taps);
    double sum = 0;
    for (int n = 0; n < taps; ++n) {
        const double m = n - alpha, x = cutoff * m;
        const double sinc = x == 0 ? 1.0 : std::sin(M_PI * x) / (M_PI * x);
        h[n] = cutoff * sinc * window[n];
        sum += h[n];
    }
    for (auto& v : h) v /= sum;
    return h;
}

std::vector<double> resamplePoly(const std::vector<double>& x, int up, int down, double beta) {
    if (up < 1 || down < 1) throw std::invalid_argument("resamplePoly: up and down must be >= 1");
    const int g = std::gcd(up, down);
    up /= g;
    down /= g;
    if (up == 1 && down == 1) return x;
    const long nIn = static_cast<long>(x.size());
    const long nOut = (nIn * up + down - 1) / down;
    const int maxRate = std::max(up, down);
    const int halfLength = 10 * maxRate;
    std::vector<double> h = firwinKaiser(2 * halfLength + 1, 1.0 / maxRate, beta);
    for (auto& v : h) v *= up;
    // scipy pads the filter in front so that the kept outputs are centred on the input samples
    const long prePad = down - halfLength % down;
    const long preRemove = (halfLength + prePad) / down;
    const long taps = static_cast<long>(h.size());
    // output k of upfirdn: sum_i x[i] hp[k down - i up], hp = h delayed by prePad (zeros outside)
    std::vector<double> y(nOut, 0.0);
    for (long k = 0; k < nOut; ++k) {
        const long j = (k + preRemove) * down - prePad;  // index into h when i = 0
        // i such that 0 <= j - i up < taps
        const long iMin = std::max(0L, j >= taps ? (j - taps) / up + 1 : 0L);
        const long iMax = std::min(nIn - 1, j >= 0 ? j / up : -1L);
        double sum = 0;
        for (long i = iMin; i <= iMax; ++i) sum += x[i] * h[j - i * up];
        y[k] = sum;
    }
    return y;
}

}  // namespace handexo::signal
