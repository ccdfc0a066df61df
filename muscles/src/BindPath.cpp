// MusclePath::bind: the path's points, wraps and spanned coordinates resolved once.

#include <algorithm>
#include <stdexcept>

#include "BoundPath.h"
#include "handexo/muscles/MusclePath.h"
#include "handexo/muscles/WrapObject.h"

namespace handexo {

namespace {

using detail::BoundPath;

// the body's slot in the path's list of distinct bodies (added when new)
int slotOf(BoundPath& path, SimTK::MobilizedBodyIndex body) {
    auto it = std::find(path.bodies.begin(), path.bodies.end(), body);
    if (it == path.bodies.end()) it = path.bodies.insert(path.bodies.end(), body);
    return static_cast<int>(it - path.bodies.begin());
}

// a coordinate a point reads; a geared follower's generalized force goes to its driver
detail::PointCoordinate bindCoordinate(const SystemBuilder& built, const std::string& name) {
    const CoordinateInfo& info = built.coordinate(name);
    detail::PointCoordinate c;
    c.handle = built.coordinateHandle(name);
    c.rangeMin = info.rangeMin;
    c.rangeMax = info.rangeMax;
    const CoordinateInfo& own = info.isFollower() ? built.coordinate(info.follows) : info;
    c.target.mobilizer = own.body;
    c.target.uInMobilizer = own.qInMobilizer;
    c.target.ratio = info.isFollower() ? info.ratio : 1;
    return c;
}

detail::BoundPoint bindPoint(const SystemBuilder& built, BoundPath& path, const PathPointSpec& p) {
    detail::BoundPoint b;
    b.kind = p.kind;
    b.slot = slotOf(path, built.bodyIndex(p.body));
    b.location = toVec3(p.location);
    if (p.kind == PathPointKind::Conditional) {
        b.condition = bindCoordinate(built, p.coordinate);
        b.lo = p.range.at(0);
        b.hi = p.range.at(1);
    }
    if (p.kind != PathPointKind::Moving) return b;
    if (p.functions.size() != 3)
        throw std::logic_error("a moving path point needs three functions (x, y, z)");
    const std::string* coordinates[3] = {&p.x_coordinate, &p.y_coordinate, &p.z_coordinate};
    for (int a = 0; a < 3; ++a) {
        detail::MovingAxis& axis = b.axes[a];
        axis.function = makeFunction(p.functions[a]);
        axis.hasCoordinate = !coordinates[a]->empty();
        if (axis.hasCoordinate) axis.coordinate = bindCoordinate(built, *coordinates[a]);
    }
    path.hasMovingPoints = true;
    return b;
}

detail::BoundWrap bindWrap(const SystemBuilder& built, BoundPath& path, const PathWrapSpec& spec,
                           const WrapObject& object, int numPoints) {
    const std::string problem = detail::checkPathWrapRange(spec, numPoints);
    if (!problem.empty()) throw std::logic_error("PathWrap of '" + spec.wrap + "': " + problem);
    detail::BoundWrap w{object.makeSurface()};
    w.slot = slotOf(path, built.bodyIndex(object.parameters().body));
    w.X_BW = object.calcTransformInBody();
    w.method = parseEllipsoidWrapMethod(spec.method);
    w.range = detail::getPathWrapRange(spec, numPoints);
    w.active = object.parameters().active;
    return w;
}

// the body and its ancestors, up to and including ground
std::vector<SimTK::MobilizedBodyIndex> ancestry(const SimTK::SimbodyMatterSubsystem& matter,
                                                SimTK::MobilizedBodyIndex body) {
    std::vector<SimTK::MobilizedBodyIndex> chain{body};
    while (chain.back() != SimTK::GroundIndex)
        chain.push_back(
            matter.getMobilizedBody(chain.back()).getParentMobilizedBody().getMobilizedBodyIndex());
    return chain;
}

template <class V, class T>
bool contains(const V& v, const T& x) {
    return std::find(v.begin(), v.end(), x) != v.end();
}

// the mobilizers between the path's bodies and their lowest common ancestor
std::vector<SimTK::MobilizedBodyIndex> findSpannedMobilizers(
    const BoundPath& path, std::vector<std::vector<SimTK::MobilizedBodyIndex>>& chains) {
    for (SimTK::MobilizedBodyIndex b : path.bodies) chains.push_back(ancestry(*path.matter, b));
    SimTK::MobilizedBodyIndex common = SimTK::GroundIndex;
    for (SimTK::MobilizedBodyIndex candidate : chains.front()) {
        bool inAll = true;
        for (const auto& c : chains) inAll = inAll && contains(c, candidate);
        if (inAll) {
            common = candidate;
            break;
        }
    }
    std::vector<SimTK::MobilizedBodyIndex> spanned;
    for (const auto& c : chains)
        for (SimTK::MobilizedBodyIndex b : c) {
            if (b == common) break;
            if (!contains(spanned, b)) spanned.push_back(b);
        }
    return spanned;
}

// the independent coordinates a moving point's axes depend on
std::vector<std::pair<SimTK::MobilizedBodyIndex, int>> findMovingMobilities(const BoundPath& path) {
    std::vector<std::pair<SimTK::MobilizedBodyIndex, int>> mobilities;
    for (const detail::BoundPoint& p : path.points)
        for (const detail::MovingAxis& a : p.axes)
            if (p.kind == PathPointKind::Moving && a.hasCoordinate)
                mobilities.push_back(
                    {a.coordinate.target.mobilizer, a.coordinate.target.uInMobilizer});
    return mobilities;
}

// the coordinates that change the length, in the model's order, and each moving axis's index
// among them
void findSpannedCoordinates(const SystemBuilder& built, BoundPath& path) {
    std::vector<std::vector<SimTK::MobilizedBodyIndex>> chains;
    const auto spanned = findSpannedMobilizers(path, chains);
    const auto moving = findMovingMobilities(path);
    for (const CoordinateInfo& info : built.coordinates()) {
        if (info.isFollower()) continue;
        const bool throughBodies = contains(spanned, info.body);
        if (!throughBodies && !contains(moving, std::make_pair(info.body, info.qInMobilizer)))
            continue;
        detail::SpannedCoordinate c;
        c.name = info.name;
        c.mobility.mobilizer = info.body;
        c.mobility.uInMobilizer = info.qInMobilizer;
        c.mobility.spanned = static_cast<int>(path.coordinates.size());
        c.isPin = SimTK::MobilizedBody::Pin::isInstanceOf(path.matter->getMobilizedBody(info.body));
        c.outboard.assign(path.matter->getNumBodies(), 0);
        for (std::size_t slot = 0; slot < chains.size(); ++slot)
            c.outboard[path.bodies[slot]] = throughBodies && contains(chains[slot], info.body);
        path.hasGeneralCoordinates = path.hasGeneralCoordinates || !c.isPin;
        path.coordinates.push_back(std::move(c));
        path.coordinateNames.push_back(info.name);
    }
    for (detail::BoundPoint& p : path.points)
        for (detail::MovingAxis& a : p.axes)
            for (const detail::SpannedCoordinate& c : path.coordinates)
                if (a.hasCoordinate)
                    if (c.mobility.mobilizer == a.coordinate.target.mobilizer &&
                        c.mobility.uInMobilizer == a.coordinate.target.uInMobilizer)
                        a.coordinate.target.spanned = c.mobility.spanned;
}

}  // namespace

MusclePath MusclePath::bind(const SystemBuilder& built, const std::vector<PathPointSpec>& points,
                            const std::vector<PathWrapSpec>& wraps,
                            const std::vector<const WrapObject*>& objects) {
    if (points.size() < 2) throw std::logic_error("a muscle path needs at least two points");
    if (objects.size() != wraps.size())
        throw std::logic_error(
            "a muscle path needs the wrap object of every PathWrap (connect the "
            "muscle before binding its path)");
    auto path = std::make_shared<BoundPath>();
    path->matter = &built.matter();
    for (const PathPointSpec& p : points) path->points.push_back(bindPoint(built, *path, p));
    for (std::size_t k = 0; k < wraps.size(); ++k)
        path->wraps.push_back(
            bindWrap(built, *path, wraps[k], *objects[k], static_cast<int>(points.size())));
    findSpannedCoordinates(built, *path);
    MusclePath bound;
    bound.m_path = std::move(path);
    return bound;
}

}  // namespace handexo
