#pragma once
/// \file
/// Causal filtering by a transfer function, as scipy's `lfilter` (direct form II transposed) and
/// `lfilter_zi` (the steady-state of a unit step).

#include <vector>

#include "handexo/signal/Butterworth.h"

namespace handexo::signal {

/// y = filter(b, a, x) with initial states `zi` (size order(); empty means zeros). On return,
/// `zf` (when given) holds the final states. Coefficients are normalised by a[0] (which must not
/// be 0; throws std::invalid_argument).
std::vector<double> lfilter(const TransferFunction& filter, const std::vector<double>& x,
                            const std::vector<double>& zi = {}, std::vector<double>* zf = nullptr);

/// The initial states for which a step input of height 1 gives a constant output from the first
/// sample on: solves (I - A^T) zi = b[1:] - a[1:] b[0] (A the companion matrix of a).
std::vector<double> lfilterZi(const TransferFunction& filter);

}  // namespace handexo::signal
