#pragma once
/// \file
/// Peak detection, as scipy's `find_peaks(x, distance=..., prominence=...)`: local maxima (the
/// middle sample of a flat top; none at the ends), then the ones closer than `minDistance`
/// samples to a higher peak are dropped, then the ones whose prominence (height above the higher
/// of the lowest points between them and a higher sample, or the end, on each side) is below
/// `minProminence`.

#include <cstddef>
#include <vector>

namespace handexo::signal {

/// Indices of the peaks of x, ascending. minDistance >= 1 sample; minProminence in units of x.
std::vector<std::size_t> findPeaks(const std::vector<double>& x, double minDistance = 1,
                                   double minProminence = 0);

/// The prominence of each of `peaks` in x.
std::vector<double> peakProminences(const std::vector<double>& x,
                                    const std::vector<std::size_t>& peaks);

}  // namespace handexo::signal
