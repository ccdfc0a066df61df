#include "ImportPaths.h"

#include <algorithm>

#include "ImportFunctions.h"

namespace handexo::osimport {

namespace {

PathPointKind kindOf(OsimPathPointType type) {
    switch (type) {
        case OsimPathPointType::Fixed:
            return PathPointKind::Fixed;
        case OsimPathPointType::Conditional:
            return PathPointKind::Conditional;
        case OsimPathPointType::Moving:
            return PathPointKind::Moving;
    }
    return PathPointKind::Fixed;
}

FunctionSpec movingFunction(const OsimMuscle& muscle, const OsimPathPoint& p,
                            const std::vector<OsimFunction>& f, const char* axis) {
    const std::string user = "MovingPathPoint '" + p.name + "' of '" + muscle.name + "' " + axis;
    if (f.size() != 1)
        throw InputError(p.where, "MovingPathPoint", p.name,
                         user + "_location: missing (OpenSim cannot evaluate the point either)");
    return importFunction(f.front(), user + "_location");
}

PathPointSpec importPoint(const OsimMuscle& muscle, const OsimPathPoint& p) {
    PathPointSpec s;
    s.where = p.where;
    s.kind = kindOf(p.type);
    s.body = p.body;
    if (p.type != OsimPathPointType::Moving) s.location = p.location;
    if (p.type == OsimPathPointType::Conditional) {
        s.coordinate = p.coordinate;
        s.range = {p.range[0], p.range[1]};
    }
    if (p.type == OsimPathPointType::Moving) {
        s.x_coordinate = p.x_coordinate;
        s.y_coordinate = p.y_coordinate;
        s.z_coordinate = p.z_coordinate;
        s.functions = {movingFunction(muscle, p, p.x_location, "x"),
                       movingFunction(muscle, p, p.y_location, "y"),
                       movingFunction(muscle, p, p.z_location, "z")};
    }
    return s;
}

}  // namespace

std::vector<PathPointSpec> importPathPoints(const OsimMuscle& muscle) {
    std::vector<PathPointSpec> points;
    for (const OsimPathPoint& p : muscle.path.points) points.push_back(importPoint(muscle, p));
    return points;
}

std::vector<PathWrapSpec> importPathWraps(ImportContext& context, const OsimMuscle& muscle) {
    std::vector<PathWrapSpec> wraps;
    const int n = int(muscle.path.points.size());
    for (const OsimPathWrap& w : muscle.path.wraps) {
        const std::string object = context.wrapObjectName(w.wrap_object);
        if (object.empty()) {
            context.leftOut(w.where, "PathWrap", w.name,
                            "of muscle '" + muscle.name + "': wrap object '" + w.wrap_object +
                                "' was not imported; the wrap is left out");
            continue;
        }
        // OpenSim's -1 (or any index below 1) is the path's first or last point
        const int first = w.range[0] < 1 ? 1 : std::min(w.range[0], n);
        const int last = w.range[1] < 1 ? n : std::min(w.range[1], n);
        if (first >= last) {
            context.leftOut(w.where, "PathWrap", w.name,
                            "of muscle '" + muscle.name + "': its range " +
                                std::to_string(w.range[0]) + " " + std::to_string(w.range[1]) +
                                " holds fewer than two of the path's " + std::to_string(n) +
                                " points; the wrap is left out");
            continue;
        }
        PathWrapSpec s;
        s.where = w.where;
        s.wrap = object;
        s.method = w.method;
        if (first != 1 || last != n) s.range = {double(first), double(last)};
        wraps.push_back(s);
    }
    return wraps;
}

}  // namespace handexo::osimport
