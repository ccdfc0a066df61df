#pragma once
// A path wrap's range (PathWrapSpec.h): checked against the path's points, and converted, in
// this one place, from the file's 1-based positions over every point to WrappedPath's 0-based
// range over the points in the path at a state. Private to muscles.

#include <optional>
#include <string>
#include <vector>

#include "handexo/muscles/PathWrapSpec.h"
#include "handexo/muscles/WrappedPath.h"

namespace handexo::detail {

/// A range as a file gives it: 1-based positions in the list of points, both ends included.
struct PathWrapRange {
    int first = 1;
    int last = 1;
};

/// What is wrong with `spec`'s range for a path of `numPoints` points ("" when nothing is).
std::string checkPathWrapRange(const PathWrapSpec& spec, int numPoints);

/// The range of `spec` (checked) over a path of `numPoints` points; the whole path without one.
PathWrapRange getPathWrapRange(const PathWrapSpec& spec, int numPoints);

/// Where a wrap of `range` applies when point i of the list is in the path iff `inPath[i]`:
/// WrappedPath's range, 0-based over the points in the path, from the first of them at or after
/// range.first to the last at or before range.last; empty when fewer than two lie there.
std::optional<PathPointRange> findActiveRange(const PathWrapRange& range,
                                              const std::vector<char>& inPath);

}  // namespace handexo::detail
