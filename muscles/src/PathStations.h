#pragma once
// The path at a state as a sequence of stations: its points in the path now, in order, and,
// where a wrap wraps, its tangent point R1, the surface points between (for drawing) and its
// tangent point R2. What the length, speed, moment arms and forces are computed from. Private
// to muscles; includes Simbody.
//
// A tangent point (and a surface point) is a station of the wrap's body: it moves with that
// body (the envelope property, WrappedPath.h). A moving point also moves on its body.

#include <vector>

#include "BoundPath.h"
#include "handexo/muscles/WrappedPointKind.h"

namespace handexo::detail {

/// One station of the path at a state. In G: m, m/s.
struct Station {
    WrappedPointKind kind = WrappedPointKind::PathPoint;
    int index = 0;         // the point's position in the muscle's list (PathPoint), or the wrap's
    int slot = 0;          // the body it is on (BoundPath::bodies)
    SimTK::Vec3 p_G, r_G;  // position, and its offset from the body's origin
    SimTK::Vec3 v_G;       // velocity (when asked for)
    double arc = 0;        // TangentPoint2: the surface length from its R1, m
    bool moving = false;   // a MovingPathPoint: dp_G holds its derivatives
    SimTK::Vec3 dp_G[3];   // dp_G / dq of the coordinate of axis x, y, z of its body (m/unit)
};

/// Whether point `point` of the list is in the path at `state` (always, unless conditional).
bool isInPath(const BoundPoint& point, const SimTK::State& state);

/// The coordinate of an axis clamped to its range (OpenSim clamps a moving point's argument),
/// and the derivative factor: 1 inside the range, 0 where clamped.
double clampToRange(const PointCoordinate& c, const SimTK::State& state, double& slope);

/// A moving point's station (calcPointStation's out-of-line part).
void calcMovingStation(const BoundPoint& p, const SimTK::State& state, const SimTK::Transform& X_GB,
                       const SimTK::SpatialVec* V_GB, Station& out);

/// Station of point `j` of the list (in the path) on a body at X_GB moving with V_GB (velocity
/// when V_GB is given).
inline void calcPointStation(const BoundPath& path, int j, const SimTK::State& state,
                             const SimTK::Transform& X_GB, const SimTK::SpatialVec* V_GB,
                             Station& out) {
    const BoundPoint& p = path.points[j];
    out.kind = WrappedPointKind::PathPoint;
    out.index = j;
    out.slot = p.slot;
    out.arc = 0;
    out.moving = p.kind == PathPointKind::Moving;
    if (out.moving) return calcMovingStation(p, state, X_GB, V_GB, out);
    out.r_G = X_GB.R() * p.location;
    out.p_G = X_GB.p() + out.r_G;
    if (V_GB) out.v_G = (*V_GB)[1] + SimTK::cross((*V_GB)[0], out.r_G);
}

/// Station at p_G on the body of `slot` (a tangent or surface point).
void calcBodyStation(const BoundPath& path, int slot, const SimTK::Vec3& p_G,
                     const SimTK::State& state, bool withVelocity, Station& out);

/// The stations of a path with wraps (calls calcWrappedPath).
std::vector<Station> calcWrappedStations(const BoundPath& path, const SimTK::State& state,
                                         bool withVelocity);

/// Calls f(station, previous) for every station of the path at `state` (Position; Velocity
/// when `withVelocity`), in order, `previous` being the station before it (nullptr for the
/// first). A path without wraps allocates nothing and fetches each body's transform once per
/// run of points on it.
template <class F>
void forEachStation(const BoundPath& path, const SimTK::State& state, bool withVelocity, F&& f) {
    if (!path.wraps.empty()) {
        const std::vector<Station> stations = calcWrappedStations(path, state, withVelocity);
        for (std::size_t i = 0; i < stations.size(); ++i)
            f(stations[i], i ? &stations[i - 1] : nullptr);
        return;
    }
    const SimTK::Transform* X_GB = nullptr;
    const SimTK::SpatialVec* V_GB = nullptr;
    int slot = -1;
    Station stations[2];  // this one and the one before, in turn
    const Station* previous = nullptr;
    for (int j = 0; j < static_cast<int>(path.points.size()); ++j) {
        const BoundPoint& p = path.points[j];
        if (p.kind == PathPointKind::Conditional && !isInPath(p, state)) continue;
        if (p.slot != slot) {
            slot = p.slot;
            const SimTK::MobilizedBody& body = path.body(slot);
            X_GB = &body.getBodyTransform(state);
            if (withVelocity) V_GB = &body.getBodyVelocity(state);
        }
        Station& station = stations[previous == &stations[0] ? 1 : 0];
        calcPointStation(path, j, state, *X_GB, V_GB, station);
        f(station, previous);
        previous = &station;
    }
}

/// Whether the segment from station a to station b lies on a wrap's surface (R1 or a surface
/// point to the next surface point or R2 of the same wrap), not straight.
inline bool isOnSurface(WrappedPointKind a, WrappedPointKind b) {
    return (a == WrappedPointKind::TangentPoint1 || a == WrappedPointKind::SurfacePoint) &&
           (b == WrappedPointKind::SurfacePoint || b == WrappedPointKind::TangentPoint2);
}

}  // namespace handexo::detail
