#pragma once
/// \file
/// Coordinate trajectories q(t) with exact first and second derivatives (rad, rad/s, rad/s^2 for
/// angles; s for time), for prescribing the finger joints in a hybrid ID/FD study.

#include <memory>
#include <string>
#include <vector>

namespace handexo {

class Trajectory {
public:
    virtual ~Trajectory() = default;
    virtual double value(double t) const = 0;
    virtual double velocity(double t) const = 0;
    virtual double acceleration(double t) const = 0;
};

/// q(t) = q0.
class ConstantTrajectory : public Trajectory {
public:
    explicit ConstantTrajectory(double q0) : m_value(q0) {}
    double value(double) const override { return m_value; }
    double velocity(double) const override { return 0; }
    double acceleration(double) const override { return 0; }

private:
    double m_value;
};

/// The paper's closing-opening motion (Fig. 7): from `offset` up by `amplitude` and back over
/// `period`, symmetric and smooth, repeated `cycles` times from `start` (0 cycles: for ever):
/// q(t) = offset + amplitude/2 (1 - cos(2 pi (t - start) / period)); q = offset outside the cycles.
/// Speed is continuous everywhere; the acceleration steps by amplitude/2 (2 pi/period)^2 at the
/// first start and last end.
class RaisedCosineTrajectory : public Trajectory {
public:
    RaisedCosineTrajectory(double amplitude, double period, int cycles = 1, double offset = 0,
                           double start = 0);
    double value(double t) const override;
    double velocity(double t) const override;
    double acceleration(double t) const override;

private:
    bool active(double t) const;
    double m_amplitude, m_period, m_offset, m_start;
    int m_cycles;
};

/// A natural cubic spline through samples (t_i, q_i): C2, with zero second derivative at both
/// ends; beyond them it continues as a straight line with the end slope.
class SplineTrajectory : public Trajectory {
public:
    /// `times` strictly increasing, at least two samples; throws std::invalid_argument otherwise.
    SplineTrajectory(std::vector<double> times, std::vector<double> values);
    double value(double t) const override;
    double velocity(double t) const override;
    double acceleration(double t) const override;

private:
    std::size_t segment(double t) const;
    std::vector<double> m_t, m_q, m_m;  // m_m: second derivatives at the knots
};

}  // namespace handexo
