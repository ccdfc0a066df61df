#pragma once
/// \file
/// Linear interpolation of an unevenly sampled signal onto a uniform time grid.

#include <vector>

namespace handexo::signal {

/// t0, t0 + 1/rate, ... up to and including t1 (within 1e-9 of a step); rate in Hz, times in s.
std::vector<double> uniformGrid(double t0, double t1, double rate);

/// x(t) at each of `queries` by linear interpolation between samples (t strictly increasing,
/// same length as x, at least 2). Queries outside [t.front(), t.back()] take the end values.
/// `queries` must be sorted ascending. Throws std::invalid_argument on bad sizes.
std::vector<double> interpolateLinear(const std::vector<double>& t, const std::vector<double>& x,
                                      const std::vector<double>& queries);

/// Central differences (one-sided at the ends) of x sampled at uniform spacing dt (MATLAB's
/// `gradient(x, dt)`): the derivative in units of x per second.
std::vector<double> gradient(const std::vector<double>& x, double dt);

}  // namespace handexo::signal
