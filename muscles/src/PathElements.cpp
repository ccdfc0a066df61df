#include "PathElements.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "PathWrapRange.h"
#include "handexo/base/PhysicalLimits.h"
#include "handexo/core/Body.h"
#include "handexo/muscles/WrapObject.h"

namespace handexo::detail {

namespace {

std::string number(double x) {
    return formatNumbers(&x, 1);
}

void reportAt(const Component& muscle, Diagnostics& d, const SourceLocation& where,
              const std::string& message) {
    d.error(where, muscle.typeName(), muscle.name(), message);
}

// two points that are always in the path, and no fixed point repeating the one before
void checkPoints(const Component& muscle, const std::vector<PathPointSpec>& points,
                 Diagnostics& d) {
    if (points.size() < 2) {
        muscle.error(
            d, "needs at least 2 <PathPoint> children (got " + std::to_string(points.size()) + ")");
        return;
    }
    const auto always = std::count_if(points.begin(), points.end(), [](const PathPointSpec& p) {
        return p.kind != PathPointKind::Conditional;
    });
    if (always < 2)
        muscle.error(d,
                     "needs at least 2 points that are always in the path (<PathPoint> or "
                     "<MovingPathPoint>; got " +
                         std::to_string(always) + ")");
    for (std::size_t k = 0; k + 1 < points.size(); ++k) {
        const PathPointSpec &a = points[k], &b = points[k + 1];
        if (a.kind == PathPointKind::Fixed && b.kind == PathPointKind::Fixed && a.body == b.body &&
            a.location == b.location)
            reportAt(muscle, d, b.where,
                     "PathPoint " + std::to_string(k + 2) + " repeats point " +
                         std::to_string(k + 1) + " (a path segment of zero length)");
    }
}

void checkConditional(const Component& muscle, const std::string& label, const PathPointSpec& p,
                      Diagnostics& d) {
    if (p.range.size() != 2) {
        reportAt(muscle, d, p.where,
                 label + ": range must be two numbers, lo hi (got " +
                     std::to_string(p.range.size()) + ")");
    } else if (!(p.range[0] <= p.range[1])) {
        reportAt(muscle, d, p.where,
                 label + ": range lo " + number(p.range[0]) + " must not exceed hi " +
                     number(p.range[1]));
    }
}

void checkMoving(const Component& muscle, const std::string& label, const PathPointSpec& p,
                 Diagnostics& d) {
    if (p.functions.size() != 3) {
        reportAt(muscle, d, p.where,
                 label + ": needs 3 <Function> children, x, y and z (got " +
                     std::to_string(p.functions.size()) + ")");
        return;
    }
    const char* axes[] = {"x", "y", "z"};
    for (int a = 0; a < 3; ++a) {
        const std::string problem = checkFunction(p.functions[a]);
        if (!problem.empty())
            reportAt(muscle, d, p.functions[a].where,
                     label + ": the " + axes[a] + " <Function>: " + problem);
    }
}

void checkWraps(const Component& muscle, const std::vector<PathWrapSpec>& wraps, int numPoints,
                Diagnostics& d) {
    for (std::size_t k = 0; k < wraps.size(); ++k) {
        const PathWrapSpec& w = wraps[k];
        const std::string label = "PathWrap " + std::to_string(k + 1) + " ('" + w.wrap + "')";
        try {
            parseEllipsoidWrapMethod(w.method);
        } catch (const std::invalid_argument& e) {
            reportAt(muscle, d, w.where, label + ": " + e.what());
        }
        const std::string problem = checkPathWrapRange(w, numPoints);
        if (!problem.empty()) reportAt(muscle, d, w.where, label + ": " + problem);
    }
}

// "NAME names no KIND" with what it is instead or the closest candidate
std::string describeDangling(const ConnectContext& context, const std::string& name,
                             const std::string& kind, const std::vector<std::string>& candidates) {
    std::string message = "'" + name + "' names no " + kind;
    if (const Component* other = context.find(name)) {
        message += " ('" + name + "' is a " + other->typeName() + ")";
    } else {
        const std::string guess = closestName(name, candidates);
        if (!guess.empty()) message += "; did you mean '" + guess + "'?";
    }
    return message;
}

// every body, coordinate and wrap object of the model, by name
struct ModelNames {
    std::vector<std::string> bodies{Body::kGround}, coordinates, wrapObjects;
};

ModelNames listNames(const ConnectContext& context) {
    ModelNames n;
    for (const Component* c : context.components()) {
        if (c->kind() == ComponentKind::Body) n.bodies.push_back(c->name());
        if (dynamic_cast<const WrapObject*>(c)) n.wrapObjects.push_back(c->name());
        for (const std::string& q : c->providedCoordinates()) n.coordinates.push_back(q);
    }
    return n;
}

bool contains(const std::vector<std::string>& v, const std::string& x) {
    return std::find(v.begin(), v.end(), x) != v.end();
}

// a point's coordinate: it exists, and the joint that makes it is built before the path
void connectCoordinate(const Component& muscle, const std::string& label,
                       const std::string& attribute, const std::string& coordinate,
                       const SourceLocation& where, const ModelNames& names,
                       ConnectContext& context, PathReferences& out) {
    if (coordinate.empty()) return;
    if (!contains(names.coordinates, coordinate)) {
        reportAt(muscle, context.diagnostics(), where,
                 label + ": " + attribute + " " +
                     describeDangling(context, coordinate, "coordinate", names.coordinates));
        return;
    }
    if (const Component* joint = context.findJointOfCoordinate(coordinate))
        if (!contains(out.joints, joint->name())) out.joints.push_back(joint->name());
}

}  // namespace

std::shared_ptr<const AttributeTable> pathPointTable(PathPointKind kind) {
    using P = PathPointSpec;
    auto t = AttributeTable::forRecord<P>();
    t->reference<P>("body", &P::body)
        .required()
        .refersTo("Body")
        .doc("body the point is on (or ground)");
    if (kind != PathPointKind::Moving)
        t->vec3<P>("location", &P::location)
            .unit("m")
            .bounds(Bounds::within(limits::kLength))
            .required()
            .doc("point in the body frame");
    if (kind == PathPointKind::Conditional) {
        t->reference<P>("coordinate", &P::coordinate)
            .required()
            .refersTo("coordinate")
            .doc("the coordinate whose value puts the point in the path");
        t->numberList<P>("range", &P::range)
            .unit("rad or m")
            .bounds(Bounds::within(limits::kAngle))
            .required()
            .doc("lo hi: in the path while lo - 1e-5 <= coordinate <= hi + 1e-5 (OpenSim's)");
    }
    if (kind == PathPointKind::Moving) {
        const char* axes[] = {"x", "y", "z"};
        std::string P::*members[] = {&P::x_coordinate, &P::y_coordinate, &P::z_coordinate};
        for (int a = 0; a < 3; ++a)
            t->reference<P>(std::string(axes[a]) + "_coordinate", members[a])
                .refersTo("coordinate")
                .doc(std::string("argument of the ") + axes[a] +
                     " function, clamped to its range (none: the function at 0)");
        addFunctions<P>(*t, &P::functions,
                        "x, y and z of the point in the body frame, m, in that order, each a "
                        "function of its coordinate (rad or m)");
    }
    return t;
}

std::shared_ptr<const AttributeTable> pathWrapTable() {
    using W = PathWrapSpec;
    auto t = AttributeTable::forRecord<W>();
    t->reference<W>("wrap", &W::wrap)
        .required()
        .refersTo("wrap object")
        .doc("the WrapSphere, WrapCylinder, WrapEllipsoid or WrapTorus to wrap over");
    t->text<W>("method", &W::method)
        .doc(
            "an ellipsoid's method: hybrid, midpoint or axial (capitalised or in capitals too, "
            "as OpenSim reads them); the other surfaces ignore it");
    t->numberList<W>("range", &W::range)
        .bounds(Bounds::within(1e6))
        .doc(
            "FIRST LAST: the points it applies to, 1-based positions in the path's list of "
            "points (every kind, in file order), both included; none: all");
    return t;
}

std::string describePoint(const std::vector<PathPointSpec>& points, std::size_t k) {
    return std::string(pathPointTag(points[k].kind)) + " " + std::to_string(k + 1);
}

void validatePath(const Component& muscle, const std::vector<PathPointSpec>& points,
                  const std::vector<PathWrapSpec>& wraps, Diagnostics& diagnostics) {
    checkPoints(muscle, points, diagnostics);
    for (std::size_t k = 0; k < points.size(); ++k) {
        if (points[k].kind == PathPointKind::Conditional)
            checkConditional(muscle, describePoint(points, k), points[k], diagnostics);
        if (points[k].kind == PathPointKind::Moving)
            checkMoving(muscle, describePoint(points, k), points[k], diagnostics);
    }
    checkWraps(muscle, wraps, static_cast<int>(points.size()), diagnostics);
}

PathReferences connectPath(const Component& muscle, const std::vector<PathPointSpec>& points,
                           const std::vector<PathWrapSpec>& wraps, ConnectContext& context) {
    const ModelNames names = listNames(context);
    PathReferences out;
    for (std::size_t k = 0; k < points.size(); ++k) {
        const PathPointSpec& p = points[k];
        const std::string label = describePoint(points, k);
        if (!contains(names.bodies, p.body))
            reportAt(muscle, context.diagnostics(), p.where,
                     label + ": body " + describeDangling(context, p.body, "Body", names.bodies));
        connectCoordinate(muscle, label, "coordinate", p.coordinate, p.where, names, context, out);
        connectCoordinate(muscle, label, "x_coordinate", p.x_coordinate, p.where, names, context,
                          out);
        connectCoordinate(muscle, label, "y_coordinate", p.y_coordinate, p.where, names, context,
                          out);
        connectCoordinate(muscle, label, "z_coordinate", p.z_coordinate, p.where, names, context,
                          out);
    }
    for (std::size_t k = 0; k < wraps.size(); ++k) {
        const auto* object = dynamic_cast<const WrapObject*>(context.find(wraps[k].wrap));
        if (!object)
            reportAt(
                muscle, context.diagnostics(), wraps[k].where,
                "PathWrap " + std::to_string(k + 1) + ": wrap " +
                    describeDangling(context, wraps[k].wrap, "wrap object", names.wrapObjects));
        out.wrapObjects.push_back(object);
    }
    return out;
}

}  // namespace handexo::detail

namespace handexo {

const char* pathPointTag(PathPointKind kind) {
    switch (kind) {
        case PathPointKind::Conditional:
            return "ConditionalPathPoint";
        case PathPointKind::Moving:
            return "MovingPathPoint";
        case PathPointKind::Fixed:
            break;
    }
    return "PathPoint";
}

}  // namespace handexo
