#include "handexo/muscles/MusclePath.h"

#include <algorithm>
#include <stdexcept>

#include "handexo/core/SystemBuilder.h"

namespace handexo {

namespace {

SimTK::Vec3 sim(const Vec3& v) {
    return {v[0], v[1], v[2]};
}
Vec3 plain(const SimTK::Vec3& v) {
    return {v[0], v[1], v[2]};
}

// the body and its ancestors, up to and including ground
std::vector<int> ancestry(const SimTK::SimbodyMatterSubsystem& matter, int body) {
    std::vector<int> chain{body};
    while (chain.back() != SimTK::GroundIndex) {
        const SimTK::MobilizedBody& b =
            matter.getMobilizedBody(SimTK::MobilizedBodyIndex(chain.back()));
        chain.push_back(b.getParentMobilizedBody().getMobilizedBodyIndex());
    }
    return chain;
}

bool contains(const std::vector<int>& v, int x) {
    return std::find(v.begin(), v.end(), x) != v.end();
}

// unit vector from a to b and the distance; a zero vector for coincident points
SimTK::Vec3 direction(const SimTK::Vec3& a, const SimTK::Vec3& b, double& distance) {
    const SimTK::Vec3 d = b - a;
    distance = d.norm();
    return distance > 1e-15 ? d / distance : SimTK::Vec3(0);
}

}  // namespace

MusclePath MusclePath::bind(const SystemBuilder& built, const std::vector<PathPointSpec>& points) {
    if (points.size() < 2) throw std::logic_error("a muscle path needs at least two points");
    MusclePath path;
    const SimTK::SimbodyMatterSubsystem& matter = built.matter();
    path.m_matter = &matter;

    // distinct bodies in path order, and each point's slot among them
    for (const auto& p : points) {
        const int body = built.bodyIndex(p.body);
        auto it = std::find(path.m_bodies.begin(), path.m_bodies.end(), body);
        if (it == path.m_bodies.end()) it = path.m_bodies.insert(path.m_bodies.end(), body);
        path.m_points.push_back({static_cast<int>(it - path.m_bodies.begin()), p.location});
    }

    // lowest common ancestor of the path's bodies
    std::vector<std::vector<int>> chains;
    for (int b : path.m_bodies) chains.push_back(ancestry(matter, b));
    int common = SimTK::GroundIndex;
    for (int candidate : chains.front()) {
        bool inAll = true;
        for (const auto& c : chains) inAll = inAll && contains(c, candidate);
        if (inAll) {
            common = candidate;
            break;
        }
    }

    // mobilizers between each body and that ancestor carry the spanned coordinates
    std::vector<int> spanned;
    for (const auto& c : chains)
        for (int b : c) {
            if (b == common) break;
            if (!contains(spanned, b)) spanned.push_back(b);
        }
    for (const CoordinateInfo& info : built.coordinates()) {
        if (info.isFollower() || !contains(spanned, info.body)) continue;
        if (!SimTK::MobilizedBody::Pin::isInstanceOf(matter.getMobilizedBody(info.body)))
            throw std::logic_error("muscle path spans coordinate '" + info.name +
                                   "', which is not on a pin mobilizer");
        Coordinate c;
        c.mobilizer = info.body;
        for (const Point& p : path.m_points)
            c.outboard.push_back(contains(chains[p.slot], info.body) ? 1 : 0);
        path.m_coordinates.push_back(std::move(c));
        path.m_coordinateNames.push_back(info.name);
    }
    return path;
}

int MusclePath::findCoordinate(const std::string& name) const {
    const auto it = std::find(m_coordinateNames.begin(), m_coordinateNames.end(), name);
    return it == m_coordinateNames.end() ? -1 : static_cast<int>(it - m_coordinateNames.begin());
}

double MusclePath::calcLength(const SimTK::State& state) const {
    const SimTK::Transform* X_GB = nullptr;
    int slot = -1;
    SimTK::Vec3 previous;
    double length = 0;
    for (std::size_t j = 0; j < m_points.size(); ++j) {
        const Point& p = m_points[j];
        if (p.slot != slot) {
            slot = p.slot;
            X_GB = &m_matter->getMobilizedBody(SimTK::MobilizedBodyIndex(m_bodies[slot]))
                        .getBodyTransform(state);
        }
        const SimTK::Vec3 p_G = *X_GB * sim(p.location);
        if (j) length += (p_G - previous).norm();
        previous = p_G;
    }
    return length;
}

double MusclePath::calcLengtheningSpeed(const SimTK::State& state) const {
    const SimTK::MobilizedBody* body = nullptr;
    int slot = -1;
    SimTK::Vec3 previousP, previousV;
    double speed = 0;
    for (std::size_t j = 0; j < m_points.size(); ++j) {
        const Point& p = m_points[j];
        if (p.slot != slot) {
            slot = p.slot;
            body = &m_matter->getMobilizedBody(SimTK::MobilizedBodyIndex(m_bodies[slot]));
        }
        const SimTK::Transform& X_GB = body->getBodyTransform(state);
        const SimTK::SpatialVec& V_GB = body->getBodyVelocity(state);
        const SimTK::Vec3 r_G = X_GB.R() * sim(p.location);
        const SimTK::Vec3 p_G = X_GB.p() + r_G;
        const SimTK::Vec3 v_G = V_GB[1] + SimTK::cross(V_GB[0], r_G);
        if (j) {
            double distance;
            speed += SimTK::dot(direction(previousP, p_G, distance), v_G - previousV);
        }
        previousP = p_G;
        previousV = v_G;
    }
    return speed;
}

void MusclePath::calcGeometry(const SimTK::State& state, PathGeometry& out, bool withSpeed) const {
    const std::size_t n = m_points.size();
    out.points.resize(n);
    out.directions.resize(n - 1);
    out.momentArms.resize(m_coordinates.size());

    // points, segments and (when asked) dL/dt = sum_k e_k . (v_{k+1} - v_k), one body transform
    // and velocity per run of points on a body
    const SimTK::MobilizedBody* body = nullptr;
    const SimTK::Transform* X_GB = nullptr;
    const SimTK::SpatialVec* V_GB = nullptr;
    int slot = -1;
    SimTK::Vec3 v_G(0), previousV(0);
    out.length = 0;
    out.lengtheningSpeed = 0;
    for (std::size_t j = 0; j < n; ++j) {
        const Point& p = m_points[j];
        if (p.slot != slot) {
            slot = p.slot;
            body = &m_matter->getMobilizedBody(SimTK::MobilizedBodyIndex(m_bodies[slot]));
            X_GB = &body->getBodyTransform(state);
            if (withSpeed) V_GB = &body->getBodyVelocity(state);
        }
        const SimTK::Vec3 r_G = X_GB->R() * sim(p.location);
        const SimTK::Vec3 p_G = X_GB->p() + r_G;
        out.points[j] = plain(p_G);
        if (withSpeed) v_G = (*V_GB)[1] + SimTK::cross((*V_GB)[0], r_G);
        if (j) {
            double distance;
            const SimTK::Vec3 e = direction(sim(out.points[j - 1]), p_G, distance);
            out.directions[j - 1] = plain(e);
            out.length += distance;
            if (withSpeed) out.lengtheningSpeed += SimTK::dot(e, v_G - previousV);
        }
        previousV = v_G;
    }

    // net pull direction at point j: g_j = e_{j-1} - e_j
    auto pull = [&](std::size_t j) {
        SimTK::Vec3 g(0);
        if (j > 0) g += sim(out.directions[j - 1]);
        if (j + 1 < n) g -= sim(out.directions[j]);
        return g;
    };

    // moment arms: r = -w . sum over outboard points of (p - o) x g
    for (std::size_t i = 0; i < m_coordinates.size(); ++i) {
        const Coordinate& c = m_coordinates[i];
        const SimTK::MobilizedBody& pin =
            m_matter->getMobilizedBody(SimTK::MobilizedBodyIndex(c.mobilizer));
        const SimTK::Transform X_GM = pin.getBodyTransform(state) * pin.getOutboardFrame(state);
        const SimTK::Vec3 w_G = X_GM.R().z();  // a pin turns about the z axis of its M frame
        SimTK::Vec3 sum(0);
        for (std::size_t j = 0; j < n; ++j)
            if (c.outboard[j]) sum += SimTK::cross(sim(out.points[j]) - X_GM.p(), pull(j));
        out.momentArms[i] = -SimTK::dot(w_G, sum);
    }
}

}  // namespace handexo
