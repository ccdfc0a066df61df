#pragma once
// The points the viewer draws of a muscle's path. The page draws every muscle with the same
// number of points in every frame (one tube of segments built once), while a path's points vary
// from state to state: a conditional via point comes and goes, a wrap adds its tangent points R1
// and R2 and its surface points between only where it wraps. So each muscle gets a fixed count
// (drawnPointCount), and each frame's path is fitted into it (appendDrawnPoints). Private to
// viewer.

#include <vector>

#include "handexo/muscles/MusclePath.h"

namespace handexo {

class Muscle;

namespace detail {

/// Surface points a wrap may draw between its tangent points; beyond, they are thinned.
constexpr int kDrawnSurfacePointsPerWrap = 24;

/// The muscle's points and, for each of its wraps, R1, R2 and kDrawnSurfacePointsPerWrap.
int drawnPointCount(const Muscle& muscle);

/// Appends `count` points (x, y, z each, m, in G) of `geometry`'s path to `out`: every point of
/// the path when they fit, the last one repeated to fill the count (a segment of zero length,
/// so the drawn length is the path's); when they do not fit, every point that is not a surface
/// point and the surface points evenly thinned (the picture keeps its shape; its length is then
/// that of fewer chords). Throws std::logic_error when even the points that are not surface points
/// exceed `count`.
void appendDrawnPoints(const PathGeometry& geometry, int count, std::vector<double>& out);

}  // namespace detail
}  // namespace handexo
