#include "DrawnPath.h"

#include <stdexcept>
#include <string>

#include "handexo/muscles/Muscle.h"

namespace handexo::detail {

int drawnPointCount(const Muscle& muscle) {
    const int perWrap = 2 + kDrawnSurfacePointsPerWrap;
    return static_cast<int>(muscle.pathPoints().size() + perWrap * muscle.pathWraps().size());
}

namespace {

// which of the path's points are drawn: all surface points, or every k-th of each run of them
std::vector<std::size_t> chooseDrawn(const PathGeometry& g, int count) {
    const std::size_t n = g.points.size();
    std::vector<std::size_t> drawn;
    std::size_t surface = 0;
    for (const PathPointTag& t : g.tags) surface += t.kind == WrappedPointKind::SurfacePoint;
    const std::size_t fixed = n - surface;
    if (fixed > static_cast<std::size_t>(count))
        throw std::logic_error("a muscle path of " + std::to_string(fixed) +
                               " points that are not surface points does not fit in " +
                               std::to_string(count) + " drawn points");
    const std::size_t room = static_cast<std::size_t>(count) - fixed;
    // keep surface point j (0-based among all surface points) when it is the first at or after
    // each multiple of surface / room: at most `room` of them, spread evenly
    std::size_t seen = 0, kept = 0;
    for (std::size_t i = 0; i < n; ++i) {
        if (g.tags[i].kind != WrappedPointKind::SurfacePoint) {
            drawn.push_back(i);
            continue;
        }
        if (surface <= room || kept * surface <= seen * room) {
            drawn.push_back(i);
            ++kept;
        }
        ++seen;
    }
    return drawn;
}

}  // namespace

void appendDrawnPoints(const PathGeometry& geometry, int count, std::vector<double>& out) {
    if (geometry.points.empty() || count <= 0) return;
    const std::vector<std::size_t> drawn = chooseDrawn(geometry, count);
    for (std::size_t k = 0; k < static_cast<std::size_t>(count); ++k) {
        const Vec3& p = geometry.points[drawn[k < drawn.size() ? k : drawn.size() - 1]];
        out.insert(out.end(), p.begin(), p.end());
    }
}

}  // namespace handexo::detail
