#include "PathWrapRange.h"

#include <cmath>

namespace handexo::detail {

namespace {
bool isWhole(double x) {
    return std::isfinite(x) && x == std::trunc(x);
}
}  // namespace

std::string checkPathWrapRange(const PathWrapSpec& spec, int numPoints) {
    const std::vector<double>& r = spec.range;
    if (r.empty()) return "";
    const std::string n = std::to_string(numPoints);
    if (r.size() != 2 || !isWhole(r[0]) || !isWhole(r[1]))
        return "range must be two whole numbers FIRST LAST (1-based positions of points)";
    if (!(1 <= r[0] && r[0] < r[1] && r[1] <= numPoints))
        return "range " + std::to_string(int(r[0])) + " " + std::to_string(int(r[1])) +
               " must satisfy 1 <= FIRST < LAST <= " + n + " (the path's points, 1-based)";
    return "";
}

PathWrapRange getPathWrapRange(const PathWrapSpec& spec, int numPoints) {
    if (spec.range.empty()) return {1, numPoints};
    return {static_cast<int>(spec.range[0]), static_cast<int>(spec.range[1])};
}

std::optional<PathPointRange> findActiveRange(const PathWrapRange& range,
                                              const std::vector<char>& inPath) {
    // position among the points in the path of each point of the list
    int first = -1, last = -1, position = 0;
    for (int i = 0; i < static_cast<int>(inPath.size()); ++i) {
        if (!inPath[i]) continue;
        if (i + 1 >= range.first && i + 1 <= range.last) {
            if (first < 0) first = position;
            last = position;
        }
        ++position;
    }
    if (first < 0 || last <= first) return std::nullopt;
    return PathPointRange{first, last};
}

}  // namespace handexo::detail
