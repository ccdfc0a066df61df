#include "handexo/studies/Trajectory.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace handexo {

RaisedCosineTrajectory::RaisedCosineTrajectory(double amplitude, double period, int cycles,
                                               double offset, double start)
    : m_amplitude(amplitude), m_period(period), m_offset(offset), m_start(start), m_cycles(cycles) {
    if (!(period > 0)) throw std::invalid_argument("raised cosine: period must be > 0 s");
    if (cycles < 0) throw std::invalid_argument("raised cosine: cycles must be >= 0");
}

bool RaisedCosineTrajectory::active(double t) const {
    return t >= m_start && (m_cycles == 0 || t <= m_start + m_cycles * m_period);
}

double RaisedCosineTrajectory::value(double t) const {
    if (!active(t)) return m_offset;
    return m_offset + 0.5 * m_amplitude * (1 - std::cos(2 * M_PI * (t - m_start) / m_period));
}

double RaisedCosineTrajectory::velocity(double t) const {
    if (!active(t)) return 0;
    const double w = 2 * M_PI / m_period;
    return 0.5 * m_amplitude * w * std::sin(w * (t - m_start));
}

double RaisedCosineTrajectory::acceleration(double t) const {
    if (!active(t)) return 0;
    const double w = 2 * M_PI / m_period;
    return 0.5 * m_amplitude * w * w * std::cos(w * (t - m_start));
}

SplineTrajectory::SplineTrajectory(std::vector<double> times, std::vector<double> values)
    : m_t(std::move(times)), m_q(std::move(values)) {
    const std::size_t n = m_t.size();
    if (n < 2 || m_q.size() != n)
        throw std::invalid_argument(
            "spline: needs at least two (time, value) samples of equal count");
    for (std::size_t i = 1; i < n; ++i)
        if (!(m_t[i] > m_t[i - 1]))
            throw std::invalid_argument("spline: times must increase strictly (sample " +
                                        std::to_string(i) + ")");
    // natural spline: tridiagonal system for the knot second derivatives (Thomas algorithm)
    m_m.assign(n, 0.0);
    std::vector<double> c(n, 0.0), d(n, 0.0);
    for (std::size_t i = 1; i + 1 < n; ++i) {
        const double h0 = m_t[i] - m_t[i - 1], h1 = m_t[i + 1] - m_t[i];
        const double a = h0 / 6, b = (h0 + h1) / 3, cc = h1 / 6;
        const double rhs = (m_q[i + 1] - m_q[i]) / h1 - (m_q[i] - m_q[i - 1]) / h0;
        const double denominator = b - a * c[i - 1];
        c[i] = cc / denominator;
        d[i] = (rhs - a * d[i - 1]) / denominator;
    }
    for (std::size_t i = n - 2; i >= 1; --i) {
        m_m[i] = d[i] - c[i] * m_m[i + 1];
        if (i == 1) break;
    }
}

std::size_t SplineTrajectory::segment(double t) const {
    const auto it = std::upper_bound(m_t.begin(), m_t.end(), t);
    const std::size_t i = it == m_t.begin() ? 0 : std::size_t(it - m_t.begin()) - 1;
    return std::min(i, m_t.size() - 2);
}

namespace {
// the spline on [t0, t1] with end values q0, q1 and second derivatives m0, m1, at t:
// value, first and second derivative
struct Piece {
    double q, dq, ddq;
};
Piece evaluate(double t0, double t1, double q0, double q1, double m0, double m1, double t) {
    const double h = t1 - t0, a = (t1 - t) / h, b = (t - t0) / h;
    Piece p;
    p.q = a * q0 + b * q1 + ((a * a * a - a) * m0 + (b * b * b - b) * m1) * h * h / 6;
    p.dq = (q1 - q0) / h - (3 * a * a - 1) / 6 * h * m0 + (3 * b * b - 1) / 6 * h * m1;
    p.ddq = a * m0 + b * m1;
    return p;
}
}  // namespace

double SplineTrajectory::value(double t) const {
    if (t < m_t.front()) return m_q.front() + velocity(m_t.front()) * (t - m_t.front());
    if (t > m_t.back()) return m_q.back() + velocity(m_t.back()) * (t - m_t.back());
    const std::size_t i = segment(t);
    return evaluate(m_t[i], m_t[i + 1], m_q[i], m_q[i + 1], m_m[i], m_m[i + 1], t).q;
}

double SplineTrajectory::velocity(double t) const {
    const double tc = std::clamp(t, m_t.front(), m_t.back());
    const std::size_t i = segment(tc);
    return evaluate(m_t[i], m_t[i + 1], m_q[i], m_q[i + 1], m_m[i], m_m[i + 1], tc).dq;
}

double SplineTrajectory::acceleration(double t) const {
    if (t < m_t.front() || t > m_t.back()) return 0;
    const std::size_t i = segment(t);
    return evaluate(m_t[i], m_t[i + 1], m_q[i], m_q[i + 1], m_m[i], m_m[i + 1], t).ddq;
}

}  // namespace handexo
