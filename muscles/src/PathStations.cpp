#include "PathStations.h"

#include <algorithm>

namespace handexo::detail {

namespace {

// OpenSim's ConditionalPathPoint is in the path within 1e-5 beyond either end of its range
constexpr double kRangeTolerance = 1e-5;

// the location of a moving point in B, and (when asked) its rate of change in B and its
// derivatives along each axis, per unit of the axis's coordinate
SimTK::Vec3 calcMovingLocation(const BoundPoint& p, const SimTK::State& state, double slope[3]) {
    SimTK::Vec3 p_B(0);
    for (int a = 0; a < 3; ++a) {
        const MovingAxis& axis = p.axes[a];
        slope[a] = 0;
        if (!axis.hasCoordinate) {
            p_B[a] = axis.function->calcValue(0);
            continue;
        }
        double inRange;
        const double q = clampToRange(axis.coordinate, state, inRange);
        p_B[a] = axis.function->calcValue(q);
        slope[a] = inRange * axis.function->calcDerivative(1, q);
    }
    return p_B;
}

}  // namespace

bool isInPath(const BoundPoint& point, const SimTK::State& state) {
    if (point.kind != PathPointKind::Conditional) return true;
    const double q = point.condition.handle.getValue(state);
    return q >= point.lo - kRangeTolerance && q <= point.hi + kRangeTolerance;
}

double clampToRange(const PointCoordinate& c, const SimTK::State& state, double& slope) {
    const double q = c.handle.getValue(state);
    slope = q >= c.rangeMin && q <= c.rangeMax ? 1 : 0;
    return std::clamp(q, c.rangeMin, c.rangeMax);
}

void calcMovingStation(const BoundPoint& p, const SimTK::State& state, const SimTK::Transform& X_GB,
                       const SimTK::SpatialVec* V_GB, Station& out) {
    double slope[3];
    const SimTK::Vec3 p_B = calcMovingLocation(p, state, slope);
    out.r_G = X_GB.R() * p_B;
    out.p_G = X_GB.p() + out.r_G;
    for (int a = 0; a < 3; ++a) out.dp_G[a] = X_GB.R().col(a) * slope[a];
    if (!V_GB) return;
    // the point's own motion on its body: dp/dq qdot along each axis
    SimTK::Vec3 v_B(0);
    for (int a = 0; a < 3; ++a)
        if (p.axes[a].hasCoordinate)
            v_B[a] = slope[a] * p.axes[a].coordinate.handle.getSpeed(state);
    out.v_G = (*V_GB)[1] + SimTK::cross((*V_GB)[0], out.r_G) + X_GB.R() * v_B;
}

void calcBodyStation(const BoundPath& path, int slot, const SimTK::Vec3& p_G,
                     const SimTK::State& state, bool withVelocity, Station& out) {
    const SimTK::MobilizedBody& body = path.body(slot);
    out.slot = slot;
    out.p_G = p_G;
    out.r_G = p_G - body.getBodyOriginLocation(state);
    out.arc = 0;
    out.moving = false;
    if (!withVelocity) return;
    const SimTK::SpatialVec& V_GB = body.getBodyVelocity(state);
    out.v_G = V_GB[1] + SimTK::cross(V_GB[0], out.r_G);
}

namespace {

// the points in the path now, as stations; inPath for the whole list
std::vector<Station> calcActiveStations(const BoundPath& path, const SimTK::State& state,
                                        bool withVelocity, std::vector<char>& inPath) {
    std::vector<Station> stations;
    inPath.assign(path.points.size(), 0);
    for (int j = 0; j < static_cast<int>(path.points.size()); ++j) {
        const BoundPoint& p = path.points[j];
        if (!isInPath(p, state)) continue;
        inPath[j] = 1;
        const SimTK::MobilizedBody& body = path.body(p.slot);
        Station s;
        calcPointStation(path, j, state, body.getBodyTransform(state),
                         withVelocity ? &body.getBodyVelocity(state) : nullptr, s);
        stations.push_back(s);
    }
    return stations;
}

// the wraps that apply now, placed in ground, and the index in path.wraps of each
std::vector<PathWrap> placeWraps(const BoundPath& path, const SimTK::State& state,
                                 const std::vector<char>& inPath, std::vector<int>& which) {
    std::vector<PathWrap> wraps;
    which.clear();
    for (int k = 0; k < static_cast<int>(path.wraps.size()); ++k) {
        const BoundWrap& w = path.wraps[k];
        if (!w.active) continue;
        const std::optional<PathPointRange> range = findActiveRange(w.range, inPath);
        if (!range) continue;
        PathWrap placed(w.surface, path.body(w.slot).getBodyTransform(state) * w.X_BW);
        placed.method = w.method;
        placed.range = range;
        wraps.push_back(std::move(placed));
        which.push_back(k);
    }
    return wraps;
}

}  // namespace

std::vector<Station> calcWrappedStations(const BoundPath& path, const SimTK::State& state,
                                         bool withVelocity) {
    std::vector<char> inPath;
    std::vector<Station> active = calcActiveStations(path, state, withVelocity, inPath);
    std::vector<int> which;
    const std::vector<PathWrap> wraps = placeWraps(path, state, inPath, which);
    if (wraps.empty()) return active;

    // every memory empty: the path is a function of the state alone (docs/wrapping-notes.md)
    std::vector<SimTK::Vec3> p_GP;
    for (const Station& s : active) p_GP.push_back(s.p_G);
    const WrappedPath wrapped = calcWrappedPath(p_GP, wraps);

    std::vector<Station> stations;
    stations.reserve(wrapped.points.size());
    for (const WrappedPoint& w : wrapped.points) {
        if (w.kind == WrappedPointKind::PathPoint) {
            stations.push_back(active[w.index]);
            continue;
        }
        const int k = which[w.index];
        Station s;
        calcBodyStation(path, path.wraps[k].slot, w.p_G, state, withVelocity, s);
        s.kind = w.kind;
        s.index = k;
        if (w.kind == WrappedPointKind::TangentPoint2)
            s.arc = wrapped.results[w.index].surfaceLength;
        stations.push_back(s);
    }
    return stations;
}

}  // namespace handexo::detail
