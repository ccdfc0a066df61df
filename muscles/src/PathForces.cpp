#include "PathForces.h"

namespace handexo::detail {

void PathForceAccumulator::add(const Station& s, const Station* previous) {
    // a straight segment; within one body it pulls only on moving points
    if (!previous || isOnSurface(previous->kind, s.kind)) return;
    const Station& a = *previous;
    const bool across = s.slot != a.slot;
    if (!across && !s.moving && !a.moving) return;
    const SimTK::Vec3 d = s.p_G - a.p_G;
    const double length = d.norm();
    if (!(length > 1e-15)) return;
    const SimTK::Vec3 f_G = (m_tension / length) * d;
    if (across) {
        m_bodyForces[m_path.bodies[a.slot]] += SimTK::SpatialVec(SimTK::cross(a.r_G, f_G), f_G);
        m_bodyForces[m_path.bodies[s.slot]] -= SimTK::SpatialVec(SimTK::cross(s.r_G, f_G), f_G);
    }
    if (a.moving) addMovingForce(a, f_G);
    if (s.moving) addMovingForce(s, -f_G);
}

void PathForceAccumulator::addMovingForce(const Station& s, const SimTK::Vec3& f_G) {
    const BoundPoint& p = m_path.points[s.index];
    for (int a = 0; a < 3; ++a) {
        if (!p.axes[a].hasCoordinate) continue;
        const MobilityTarget& t = p.axes[a].coordinate.target;
        m_mobilityForces[t.uIndex(*m_path.matter, m_state)] += t.ratio * SimTK::dot(f_G, s.dp_G[a]);
    }
}

}  // namespace handexo::detail
