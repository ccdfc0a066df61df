#pragma once
/// \file
/// Anti-aliased rational resampling, as scipy's `resample_poly(x, up, down)` with its default
/// window ('kaiser', 5.0) and padtype 'constant' (zeros beyond the ends): a linear-phase
/// low-pass FIR with cutoff 1/max(up, down) of Nyquist and 2 * 10 * max(up, down) + 1 taps, scaled
/// by `up`, applied to the signal upsampled by `up` and kept every `down`th sample, delayed so that
/// output sample k lies at input time k * down / up; ceil(len(x) * up / down) samples.

#include <vector>

namespace handexo::signal {

/// The modified Bessel function of the first kind, order 0.
double besselI0(double x);

/// Symmetric Kaiser window of `length` points (scipy.signal.windows.kaiser(M, beta, sym=True)).
std::vector<double> kaiserWindow(int length, double beta);

/// scipy's firwin(numtaps, cutoff, window=('kaiser', beta)): a low-pass windowed sinc with cutoff
/// relative to Nyquist, scaled to unit gain at DC.
std::vector<double> firwinKaiser(int taps, double cutoff, double beta);

/// resample_poly(x, up, down). up, down >= 1 (reduced by their gcd first). Throws
/// std::invalid_argument for a bad factor.
std::vector<double> resamplePoly(const std::vector<double>& x, int up, int down, double beta = 5.0);

}  // namespace handexo::signal
