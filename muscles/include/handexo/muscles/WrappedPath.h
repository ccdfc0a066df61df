#pragma once
/// \file
/// A muscle path with its wrap surfaces applied, in ground: OpenSim's
/// GeometryPath::applyWrapObjects and calcLengthAfterPathComputation as one pure function.
///
/// \par Frames
/// G is ground. W_k is the frame of wrap k's surface, at X_GW in G (it moves with whichever
/// body carries the surface). Path points are given in G; each wrap's result is in its W_k.
///
/// \par Theory
/// The path starts as its points, in order. Each pass applies the wraps in turn (one pass for a
/// single wrap, up to 8 for more): wrap k first takes its own tangent points out of the path,
/// then tries each straight segment between the first and the last point of its range (the
/// segments in between may start or end at another wrap's tangent points; the segment between a
/// wrap's own R1 and R2 is skipped). The first segment that wraps with MandatoryWrap is taken;
/// otherwise, of those that wrap with Wrapped, the one whose length grows least,
/// |A R1| + surface + |R2 B| - |A B|. R1 and R2 of the wrap taken are put into the path between
/// that segment's ends. After a pass the length is compared with the previous pass's; the passes
/// stop when it changed by less than 0.5 mm (OpenSim's tolerance). After the first pass of two
/// or more wraps, if the first wrap's last segment did not wrap (NoIntersection,
/// QuadrantExcluded, BeyondEnds) and the second's had an end point inside, the first two swap
/// places and the first one's points leave the path. The length is the sum of the straight
/// segments and of each wrap's surface length.
///
/// \par Moment arms and forces
/// R1 and R2 belong to wrap k's surface, hence to its body. For a geodesic wrap (sphere,
/// cylinder) the path is the shortest one over the surface, so its length is stationary with
/// respect to sliding R1 and R2 along the surface: to first order, moving the bodies changes L
/// as if R1 and R2 were points fixed on the wrap's body (tested in WrappedPathTest). Hence
/// dL/dq = sum over the straight segments of e . (dp_end/dq - dp_start/dq), with R1 and R2
/// moving with the wrap's body, and the moment arm -dL/dq is that of a path through fixed
/// points. The tension T acts on the wrap's body as T e at R1 towards P and T e at R2 towards S,
/// which is also the resultant, force and moment, of the frictionless pressure of the wrapped
/// part on the surface. OpenSim does the same: its PathWrapPoints sit on the wrap object's frame
/// and GeometryPath::produceForces applies a point force at each point whose neighbour is on
/// another body. For WrapEllipsoid's plane section and WrapTorus's local cylinder the length is
/// not exactly stationary, and that moment arm differs from -dL/dq by the difference.
///
/// \par Where this differs from OpenSim (GeometryPath.cpp at opensim-core 0435b08)
///  - Points and ranges: OpenSim's range is 1-based, -1 meaning the first or last point, and
///    refers to all points, active or not (it moves inwards to the nearest active ones). Here
///    every point given is active and the range is 0-based, both ends inclusive: an importer
///    maps OpenSim's range onto the active points it passes.
///  - Memory: OpenSim keeps the previous WrapResult in the PathWrap (mutable), in the body's
///    frame, and its copy resets the scale factor to NaN, so the tangent points a surface reads
///    from it are NaN. Here the memory is explicit, in W_k: passed in with each wrap, returned
///    in the result for the next call.
///  - OpenSim skips a segment whose two ends are tangent points of the same wrap object, so two
///    path wraps sharing one object also skip the segment between them; here only a wrap's own
///    R1 - R2 segment is skipped.

#include <optional>
#include <utility>
#include <variant>
#include <vector>

#include "handexo/muscles/WrapCylinder.h"
#include "handexo/muscles/WrapEllipsoid.h"
#include "handexo/muscles/WrapResult.h"
#include "handexo/muscles/WrapSphere.h"
#include "handexo/muscles/WrapTorus.h"
#include "handexo/muscles/WrappedPointKind.h"

namespace handexo {

/// One of the four wrap surfaces.
using WrapSurface = std::variant<WrapSphere, WrapCylinder, WrapEllipsoid, WrapTorus>;

/// The path points a wrap applies to: indices into the path's points, both inclusive.
struct PathPointRange {
    int first = 0;
    int last = 0;
};

/// One wrap of a path (OpenSim's PathWrap with its wrap object placed in ground).
struct PathWrap {
    PathWrap(WrapSurface surface, const SimTK::Transform& X_GW)
        : surface(std::move(surface)), X_GW(X_GW) {}

    WrapSurface surface;    ///< the surface, dimensions in m, in its frame W
    SimTK::Transform X_GW;  ///< pose of W in ground, m
    EllipsoidWrapMethod method = EllipsoidWrapMethod::Hybrid;  ///< used by a WrapEllipsoid only
    std::optional<PathPointRange> range;  ///< the points it applies to; all when empty
    WrapMemory memory;  ///< what this wrap returned in WrappedPath::memory last time
};

/// A point of the wrapped path.
struct WrappedPoint {
    SimTK::Vec3 p_G;  ///< position in ground, m
    WrappedPointKind kind = WrappedPointKind::PathPoint;
    int index = 0;  ///< the path point's index (PathPoint) or the wrap's index (the others)
};

/// The path with its wraps applied.
struct WrappedPath {
    /// The path in order: path points, and for each wrap that wrapped its R1, the points on
    /// its surface between R1 and R2 (WrapResult::p_WQ without its ends), and its R2.
    std::vector<WrappedPoint> points;
    double length = 0;  ///< straight segments plus surface lengths, m
    /// Per wrap, in W_k: the wrap it applied, or (status only) why its last segment tried did
    /// not wrap.
    std::vector<WrapResult> results;
    /// Per wrap: the memory to pass in PathWrap::memory at the next call.
    std::vector<WrapMemory> memory;
};

/// Applies `wraps` (in order) to the path through `p_GP` (m, in ground, at least two points).
/// Throws std::invalid_argument for fewer than two points or a range outside
/// 0 <= first < last <= p_GP.size() - 1.
WrappedPath calcWrappedPath(const std::vector<SimTK::Vec3>& p_GP,
                            const std::vector<PathWrap>& wraps);

}  // namespace handexo
