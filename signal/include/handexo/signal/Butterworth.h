#pragma once
/// \file
/// Butterworth filter design, coefficient for coefficient as MATLAB's `butter` and scipy's
/// `signal.butter(N, Wn, btype, output='ba')`: the analog prototype's poles
/// -exp(i pi (2k + N + 1) / 2N), the band edges prewarped (w = 4 tan(pi Wn / 2)), the lowpass to
/// lowpass/highpass/bandpass transformation on zeros, poles and gain, the bilinear transform at
/// fs = 2 and the expansion of zeros and poles into polynomials.

#include <complex>
#include <vector>

namespace handexo::signal {

enum class FilterType { LowPass, HighPass, BandPass };

/// A rational transfer function H(z) = (b0 + b1 z^-1 + ...) / (a0 + a1 z^-1 + ...), a0 = 1.
struct TransferFunction {
    std::vector<double> b, a;
    /// max(len(b), len(a)) - 1: the number of states (2N for an order-N band-pass).
    int order() const;
};

/// Order `order` (>= 1) Butterworth filter. `cutoff` holds one edge (low-, high-pass) or two
/// (band-pass, low < high), each relative to the Nyquist frequency, in (0, 1).
/// Throws std::invalid_argument on anything else.
TransferFunction butter(int order, const std::vector<double>& cutoff, FilterType type);

/// The same with edges in Hz for a signal sampled at `sampleRate` Hz.
TransferFunction butterHz(int order, const std::vector<double>& cutoffHz, double sampleRate,
                          FilterType type);

/// H(exp(i 2 pi f / fs)): the frequency response at `frequency` Hz for sampling rate `sampleRate`.
std::complex<double> frequencyResponse(const TransferFunction& filter, double frequency,
                                       double sampleRate);

}  // namespace handexo::signal
