#pragma once
/// \file
/// A muscle path bound to a built system, computed as OpenSim's GeometryPath computes it: the
/// points in the path at the state, then the wraps in their order, then the length, the
/// lengthening speed, the points and directions, and the moment arms.
///
/// \par Frames
/// G is ground; B the body a path point is on; W a wrap surface's frame. Positions, directions
/// and axes are in G.
///
/// \par The path at a state
///  1. The points in the path: every PathPoint and MovingPathPoint, and each ConditionalPathPoint
///     whose coordinate lies within its range (PathPointSpec.h), in the muscle's order.
///  2. The wraps, in order (WrappedPath.h), each over the points of its range that are in the
///     path (PathWrapSpec.h); an inactive wrap object is skipped. A wrap that wraps puts its
///     tangent points R1, R2 into the path, and for drawing the points of its surface between.
///     Nothing is carried from one state to the next: every wrap starts without memory
///     (docs/wrapping-notes.md says why that gives OpenSim's numbers).
///  3. L = the straight segments plus each wrap's surface length.
///
/// \par Theory
/// With e_k the unit vector of a straight segment and, at a point j of the path that is no
/// surface point, g_j = e_in - e_out over the straight segments there (R1 has none out, R2 none
/// in), dL/dt = sum_j v_j . g_j. A tangent point moves as the point of the wrap's body it is at:
/// for a geodesic wrap the length is stationary under sliding R1, R2 on the surface (the
/// envelope property, WrappedPath.h), so to first order L changes as if they were fixed there. A
/// moving point moves on its body too, by dp_B/dq qdot along each axis. The moment arm about a
/// spanned coordinate is r_i = -dL/dq_i (positive when tension turns the coordinate the positive
/// way: flexors have r > 0 about a flexion coordinate):
///  - on a pin (unit axis w through o), every point outboard of it moves with dp/dq = w x (p - o),
///    so r = -w . sum_{outboard j} (p_j - o) x g_j exactly (the fast path);
///  - on any other mobilizer, r_i is the generalized force on its mobility of a unit tension,
///    J^T F of PathTensionForce's point forces at T = 1 (Simbody's system Jacobian transpose,
///    OpenSim's MomentArmSolver). It equals -dL/dq_i wherever q_i' = u_i (a slider, a
///    function-based mobilizer: OpenSim's CustomJoint); for a mobility whose u is not a q' (a
///    ball's angular velocity) it is the torque per newton of tension about that u;
///  - both add a moving point's own share, -g_j . R_GB dp_B/dq, about the coordinate of each of
///    its axes (a geared follower's through its driver's ratio).
/// The spanned coordinates are those of the mobilizers on the tree path between the path's
/// bodies (points' and wraps') below their lowest common ancestor, and the moving points'
/// coordinates; no other coordinate changes L. Moment arms ignore constraints: with a
/// coordinate coupler, OpenSim's MomentArmSolver also adds the coupled coordinates' shares.
///
/// Names are resolved once by bind(); evaluation looks nothing up by name. A path without wraps
/// allocates nothing per call (beyond PathGeometry's first use) and fetches each body transform
/// once per run of points on it.

#include <memory>
#include <string>
#include <vector>

#include "handexo/base/Attribute.h"
#include "handexo/muscles/PathPointSpec.h"
#include "handexo/muscles/PathWrapSpec.h"
#include "handexo/muscles/WrappedPointKind.h"

namespace SimTK {
class State;
}  // namespace SimTK

namespace handexo {

class SystemBuilder;
class WrapObject;

namespace detail {
struct BoundPath;
}

/// What a point of PathGeometry::points is.
struct PathPointTag {
    WrappedPointKind kind = WrappedPointKind::PathPoint;
    /// PathPoint: its position in the muscle's list of points (0-based); the others: the wrap's
    /// position in the muscle's list of PathWraps.
    int index = 0;
    /// The Simbody MobilizedBodyIndex of the body it moves with (a wrap's for R1, R2 and the
    /// surface points).
    int body = 0;
};

/// The path at one State, as calcGeometry fills it. Reuse one object to avoid allocations.
struct PathGeometry {
    double length = 0;               ///< L, m
    double lengtheningSpeed = 0;     ///< dL/dt, m/s (0 unless asked for)
    std::vector<double> momentArms;  ///< r_i = -dL/dq_i, m (rad for a translation), in
                                     ///< getCoordinateNames() order
    /// p_G of every point of the path, m: the points in the path, and where a wrap wraps, its R1,
    /// the points of its surface between (for drawing) and its R2
    std::vector<Vec3> points;
    std::vector<PathPointTag> tags;  ///< what each of `points` is
    std::vector<Vec3> directions;    ///< e_k, unit vector from point k to k + 1, in G
    /// g_j = dL/dp_j at each point, in G: the unit vector of the straight segment into it minus
    /// that of the one out of it (0 at surface points); a tension T pulls the point with -T g_j
    std::vector<Vec3> pulls;
};

class MusclePath {
public:
    /// Resolves the bodies and coordinates of `points` and the wraps `wraps` over `objects`
    /// (objects[k] is the wrap object wraps[k] names) in `built` (a SystemBuilder whose bodies
    /// exist: Model::built(), or the builder inside addToSystem). Throws std::out_of_range for
    /// an unknown body or coordinate and std::logic_error for fewer than two points or a wrap
    /// without its object.
    static MusclePath bind(const SystemBuilder& built, const std::vector<PathPointSpec>& points,
                           const std::vector<PathWrapSpec>& wraps = {},
                           const std::vector<const WrapObject*>& objects = {});

    /// Points in the muscle's list (every kind, in the path now or not).
    int getNumPoints() const;
    int getNumWraps() const;
    /// Names of the spanned coordinates, in the model's coordinate order.
    const std::vector<std::string>& getCoordinateNames() const;
    /// Index of `name` in getCoordinateNames(), or -1 when the path does not span it.
    int findCoordinate(const std::string& name) const;

    /// L at `state` (realized to Position), m.
    double calcLength(const SimTK::State& state) const;
    /// dL/dt at `state` (realized to Velocity), m/s.
    double calcLengtheningSpeed(const SimTK::State& state) const;
    /// Length, points, directions and moment arms at `state` (Position); also the lengthening
    /// speed when `withSpeed` (then Velocity is needed).
    void calcGeometry(const SimTK::State& state, PathGeometry& out, bool withSpeed = true) const;

    /// The resolved path (for the muscle's force; private to muscles).
    const detail::BoundPath& getBound() const { return *m_path; }

private:
    std::shared_ptr<const detail::BoundPath> m_path;
};

}  // namespace handexo
