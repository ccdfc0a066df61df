#pragma once
/// \file
/// Zero-phase forward-backward filtering, as MATLAB's `filtfilt(b, a, x)` and scipy's
/// `filtfilt(b, a, x, padtype='odd', padlen=...)`: the signal is extended at both ends by an odd
/// reflection about its end values (2 x[0] - x[k]), filtered forward with initial states
/// lfilterZi * (first value), reversed, filtered again the same way, reversed and trimmed.
/// The magnitude response is |H|^2 and the phase is zero.

#include <vector>

#include "handexo/signal/Butterworth.h"

namespace handexo::signal {

/// MATLAB's padding, 3 * (max(len(a), len(b)) - 1) samples: 3 * order for a low/high-pass.
int matlabPadLength(const TransferFunction& filter);
/// scipy's default padding, 3 * max(len(a), len(b)) samples.
int scipyPadLength(const TransferFunction& filter);

/// Forward-backward filtering with `padLength` reflected samples each side (-1: MATLAB's).
/// Throws std::invalid_argument when x has no more than padLength samples.
std::vector<double> filtfilt(const TransferFunction& filter, const std::vector<double>& x,
                             int padLength = -1);

}  // namespace handexo::signal
