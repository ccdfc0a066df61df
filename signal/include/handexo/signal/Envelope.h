#pragma once
/// \file
/// EMG envelopes: rectification and a centred moving RMS.

#include <vector>

namespace handexo::signal {

/// |x| sample by sample.
std::vector<double> rectify(const std::vector<double>& x);

/// Centred moving root mean square over `window` samples (the paper's window of 30 with an
/// overlap of 29: one output per input sample). Sample i averages x^2 over
/// [i - floor(window/2), i + ceil(window/2) - 1] (MATLAB's movmean convention for even windows),
/// clipped to the signal: the window shrinks at the ends. Same units as x. Throws
/// std::invalid_argument when window < 1.
std::vector<double> movingRms(const std::vector<double>& x, int window);

}  // namespace handexo::signal
