#include "handexo/muscles/MusclePath.h"

#include <algorithm>
#include <optional>

#include "BoundPath.h"
#include "PathForces.h"
#include "PathStations.h"

namespace handexo {

namespace {

using detail::Station;

Vec3 plain(const SimTK::Vec3& v) {
    return {v[0], v[1], v[2]};
}
SimTK::Vec3 sim(const Vec3& v) {
    return {v[0], v[1], v[2]};
}

// unit vector from a to b and the distance; a zero vector for coincident points
SimTK::Vec3 direction(const SimTK::Vec3& a, const SimTK::Vec3& b, double& distance) {
    const SimTK::Vec3 d = b - a;
    distance = d.norm();
    return distance > 1e-15 ? d / distance : SimTK::Vec3(0);
}

// dL/dq of the independent coordinates from the moving points' own motion: for a straight
// segment a -> b with unit vector e, e . (dp_b/dq - dp_a/dq)
void addMovingDerivatives(const detail::BoundPath& path, const Station& s, const SimTK::Vec3& e,
                          double sign, std::vector<double>& dLdq) {
    const detail::BoundPoint& p = path.points[s.index];
    for (int a = 0; a < 3; ++a) {
        if (!p.axes[a].hasCoordinate) continue;
        const detail::MobilityTarget& t = p.axes[a].coordinate.target;
        dLdq[t.spanned] += sign * t.ratio * SimTK::dot(e, s.dp_G[a]);
    }
}

// about a pin with unit axis w through o: r = -w . sum over outboard points of (p - o) x g
double calcPinMomentArm(const detail::BoundPath& path, const detail::SpannedCoordinate& c,
                        const SimTK::State& state, const PathGeometry& g) {
    const SimTK::MobilizedBody& pin = path.matter->getMobilizedBody(c.mobility.mobilizer);
    const SimTK::Transform X_GM = pin.getBodyTransform(state) * pin.getOutboardFrame(state);
    const SimTK::Vec3 w_G = X_GM.R().z();  // a pin turns about the z axis of its M frame
    SimTK::Vec3 sum(0);
    for (std::size_t j = 0; j < g.points.size(); ++j)
        if (c.outboard[g.tags[j].body] && g.tags[j].kind != WrappedPointKind::SurfacePoint)
            sum += SimTK::cross(sim(g.points[j]) - X_GM.p(), sim(g.pulls[j]));
    return -SimTK::dot(w_G, sum);
}

// the generalized forces of a unit tension along the path, J^T F plus the moving points'
struct UnitTensionForces {
    SimTK::Vector_<SimTK::SpatialVec> bodyForces;
    SimTK::Vector mobilityForces;
    UnitTensionForces(const SimTK::SimbodyMatterSubsystem& matter, const SimTK::State& state)
        : bodyForces(matter.getNumBodies(), SimTK::SpatialVec(SimTK::Vec3(0), SimTK::Vec3(0))),
          mobilityForces(state.getNU(), 0.0) {}
};

// r_i: in closed form about a pin, else the generalized force of a unit tension on mobility i;
// both with the moving points' share
void calcMomentArms(const detail::BoundPath& path, const SimTK::State& state,
                    const std::vector<double>& dLdq, const UnitTensionForces* unit,
                    PathGeometry& out) {
    for (std::size_t i = 0; i < path.coordinates.size(); ++i) {
        const detail::SpannedCoordinate& c = path.coordinates[i];
        if (!c.isPin) continue;
        out.momentArms[i] = calcPinMomentArm(path, c, state, out);
        if (path.hasMovingPoints) out.momentArms[i] -= dLdq[i];
    }
    if (!unit) return;
    SimTK::Vector f;  // J^T F
    path.matter->multiplyBySystemJacobianTranspose(state, unit->bodyForces, f);
    for (std::size_t i = 0; i < path.coordinates.size(); ++i) {
        const detail::SpannedCoordinate& c = path.coordinates[i];
        if (c.isPin) continue;
        const SimTK::UIndex u = c.mobility.uIndex(*path.matter, state);
        out.momentArms[i] = f[u] + unit->mobilityForces[u];
    }
}

}  // namespace

int MusclePath::getNumPoints() const {
    return static_cast<int>(m_path->points.size());
}

int MusclePath::getNumWraps() const {
    return static_cast<int>(m_path->wraps.size());
}

const std::vector<std::string>& MusclePath::getCoordinateNames() const {
    return m_path->coordinateNames;
}

int MusclePath::findCoordinate(const std::string& name) const {
    const auto& names = m_path->coordinateNames;
    const auto it = std::find(names.begin(), names.end(), name);
    return it == names.end() ? -1 : static_cast<int>(it - names.begin());
}

double MusclePath::calcLength(const SimTK::State& state) const {
    double length = 0;
    detail::forEachStation(*m_path, state, false, [&](const Station& s, const Station* previous) {
        if (!previous) return;
        if (detail::isOnSurface(previous->kind, s.kind))
            length += s.arc;  // R2 carries the surface length, the others 0
        else
            length += (s.p_G - previous->p_G).norm();
    });
    return length;
}

double MusclePath::calcLengtheningSpeed(const SimTK::State& state) const {
    double speed = 0;
    detail::forEachStation(*m_path, state, true, [&](const Station& s, const Station* previous) {
        if (!previous || detail::isOnSurface(previous->kind, s.kind)) return;
        double distance;
        speed += SimTK::dot(direction(previous->p_G, s.p_G, distance), s.v_G - previous->v_G);
    });
    return speed;
}

void MusclePath::calcGeometry(const SimTK::State& state, PathGeometry& out, bool withSpeed) const {
    const detail::BoundPath& path = *m_path;
    out.points.clear();
    out.tags.clear();
    out.directions.clear();
    out.pulls.clear();
    out.length = 0;
    out.lengtheningSpeed = 0;
    out.momentArms.resize(path.coordinates.size());
    std::vector<double> dLdq;  // the moving points' share, per spanned coordinate
    if (path.hasMovingPoints) dLdq.assign(path.coordinates.size(), 0.0);
    std::optional<UnitTensionForces> unit;
    if (path.hasGeneralCoordinates) unit.emplace(*path.matter, state);
    std::optional<detail::PathForceAccumulator> forces;
    if (unit) forces.emplace(path, state, 1.0, unit->bodyForces, unit->mobilityForces);

    // points, segments, L and (when asked) dL/dt = sum over straight segments e . (v_b - v_a)
    detail::forEachStation(path, state, withSpeed, [&](const Station& s, const Station* previous) {
        SimTK::Vec3 pull(0);  // g_j, the segment in so far
        if (previous) {
            double distance;
            const SimTK::Vec3 e = direction(previous->p_G, s.p_G, distance);
            out.directions.push_back(plain(e));
            if (detail::isOnSurface(previous->kind, s.kind)) {
                out.length += s.arc;  // R2 carries the surface length, the others 0
            } else {
                out.length += distance;
                if (withSpeed) out.lengtheningSpeed += SimTK::dot(e, s.v_G - previous->v_G);
                if (previous->moving) addMovingDerivatives(path, *previous, e, -1, dLdq);
                if (s.moving) addMovingDerivatives(path, s, e, 1, dLdq);
                out.pulls.back() = plain(sim(out.pulls.back()) - e);
                pull += e;
            }
        }
        out.points.push_back(plain(s.p_G));
        out.tags.push_back({s.kind, s.index, int(path.bodies[s.slot])});
        out.pulls.push_back(plain(pull));
        if (forces) forces->add(s, previous);
    });
    calcMomentArms(path, state, dLdq, unit ? &*unit : nullptr, out);
}

}  // namespace handexo
