#include "handexo/signal/Butterworth.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace handexo::signal {

namespace {

using Complex = std::complex<double>;
using Roots = std::vector<Complex>;

// zeros, poles and gain, as scipy's zpk functions pass them along
struct Zpk {
    Roots z, p;
    double k = 1;
};

// buttap: no zeros, poles on the unit circle in the left half plane, unit gain
Zpk prototype(int order) {
    Zpk f;
    for (int m = -order + 1; m < order; m += 2)
        f.p.push_back(-std::exp(Complex(0, M_PI * m / (2.0 * order))));
    return f;
}

Complex product(const Roots& r, Complex offset, double sign) {
    Complex prod = 1;
    for (const Complex& x : r) prod *= offset + sign * x;
    return prod;
}

Zpk lowpassToLowpass(Zpk f, double wo) {
    const int degree = static_cast<int>(f.p.size() - f.z.size());
    for (auto& z : f.z) z *= wo;
    for (auto& p : f.p) p *= wo;
    f.k *= std::pow(wo, degree);
    return f;
}

Zpk lowpassToHighpass(const Zpk& f, double wo) {
    const std::size_t degree = f.p.size() - f.z.size();
    Zpk h;
    for (const auto& z : f.z) h.z.push_back(wo / z);
    for (const auto& p : f.p) h.p.push_back(wo / p);
    h.z.insert(h.z.end(), degree, Complex(0));
    h.k = f.k * std::real(product(f.z, 0, -1) / product(f.p, 0, -1));
    return h;
}

Zpk lowpassToBandpass(const Zpk& f, double wo, double bw) {
    const int degree = static_cast<int>(f.p.size() - f.z.size());
    Zpk h;
    auto transform = [&](const Roots& in, Roots& out) {
        Roots minus;
        for (const auto& r : in) {
            const Complex lp = r * bw / 2.0;
            const Complex root = std::sqrt(lp * lp - wo * wo);
            out.push_back(lp + root);
            minus.push_back(lp - root);
        }
        out.insert(out.end(), minus.begin(), minus.end());
    };
    transform(f.z, h.z);
    transform(f.p, h.p);
    h.z.insert(h.z.end(), degree, Complex(0));
    h.k = f.k * std::pow(bw, degree);
    return h;
}

// bilinear_zpk at fs = 2 (fs2 = 4)
Zpk bilinear(const Zpk& f) {
    constexpr double fs2 = 4.0;
    const std::size_t degree = f.p.size() - f.z.size();
    Zpk d;
    for (const auto& z : f.z) d.z.push_back((fs2 + z) / (fs2 - z));
    for (const auto& p : f.p) d.p.push_back((fs2 + p) / (fs2 - p));
    d.z.insert(d.z.end(), degree, Complex(-1));
    d.k = f.k * std::real(product(f.z, fs2, -1) / product(f.p, fs2, -1));
    return d;
}

// numpy.poly: the monic polynomial with these roots, highest power first
std::vector<double> poly(const Roots& roots) {
    std::vector<Complex> c{1.0};
    for (const Complex& r : roots) {
        std::vector<Complex> next(c.size() + 1, 0.0);
        for (std::size_t i = 0; i < c.size(); ++i) {
            next[i] += c[i];
            next[i + 1] -= r * c[i];
        }
        c = std::move(next);
    }
    std::vector<double> out;
    for (const auto& x : c) out.push_back(x.real());  // roots come in conjugate pairs
    return out;
}

void checkEdge(double w) {
    if (!(w > 0 && w < 1))
        throw std::invalid_argument("butter: a cutoff relative to Nyquist must be in (0, 1), got " +
                                    std::to_string(w));
}

}  // namespace

int TransferFunction::order() const {
    return static_cast<int>(std::max(a.size(), b.size())) - 1;
}

TransferFunction butter(int order, const std::vector<double>& cutoff, FilterType type) {
    if (order < 1) throw std::invalid_argument("butter: the order must be >= 1");
    const std::size_t edges = type == FilterType::BandPass ? 2 : 1;
    if (cutoff.size() != edges)
        throw std::invalid_argument(
            std::string("butter: a ") +
            (edges == 2 ? "band-pass needs two" : "low/high-pass needs one") + " cutoff");
    for (double w : cutoff) checkEdge(w);
    if (edges == 2 && !(cutoff[0] < cutoff[1]))
        throw std::invalid_argument("butter: band-pass edges must be increasing");

    std::vector<double> warped;
    for (double w : cutoff) warped.push_back(4.0 * std::tan(M_PI * w / 2.0));
    Zpk f = prototype(order);
    switch (type) {
        case FilterType::LowPass:
            f = lowpassToLowpass(f, warped[0]);
            break;
        case FilterType::HighPass:
            f = lowpassToHighpass(f, warped[0]);
            break;
        case FilterType::BandPass:
            f = lowpassToBandpass(f, std::sqrt(warped[0] * warped[1]), warped[1] - warped[0]);
            break;
    }
    f = bilinear(f);
    TransferFunction tf;
    tf.b = poly(f.z);
    for (auto& x : tf.b) x *= f.k;
    tf.a = poly(f.p);
    return tf;
}

TransferFunction butterHz(int order, const std::vector<double>& cutoffHz, double sampleRate,
                          FilterType type) {
    if (!(sampleRate > 0)) throw std::invalid_argument("butter: the sample rate must be > 0");
    std::vector<double> w;
    for (double f : cutoffHz) w.push_back(f / (sampleRate / 2.0));
    return butter(order, w, type);
}

std::complex<double> frequencyResponse(const TransferFunction& filter, double frequency,
                                       double sampleRate) {
    const Complex zinv = std::exp(Complex(0, -2.0 * M_PI * frequency / sampleRate));
    auto evaluate = [&](const std::vector<double>& c) {
        Complex sum = 0, power = 1;
        for (double x : c) {
            sum += x * power;
            power *= zinv;
        }
        return sum;
    };
    return evaluate(filter.b) / evaluate(filter.a);
}

}  // namespace handexo::signal
