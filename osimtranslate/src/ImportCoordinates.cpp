#include "ImportCoordinates.h"

#include <algorithm>

#include "handexo/base/PhysicalLimits.h"
#include "handexo/base/Table.h"

namespace handexo::osimport {

namespace {

std::string label(const OsimJoint& joint, const OsimCoordinate& c) {
    return std::string(osimJointTypeName(joint.type)) + " '" + joint.name + "' coordinate '" +
           c.name + "'";
}

// the magnitude handexo's attribute bounds allow (a slider's in m, any other's in rad)
double limitOf(const OsimJoint& joint) {
    return joint.type == OsimJointType::Slider ? limits::kLength : limits::kAngle;
}

// OpenSim files before 2.0 write "no range" as +-999999.9
void clampRange(ImportContext& context, const OsimJoint& joint, const OsimCoordinate& c,
                CoordinateSpec& s) {
    const double limit = limitOf(joint);
    if (s.range_min >= -limit && s.range_max <= limit) return;
    s.range_min = std::max(s.range_min, -limit);
    s.range_max = std::min(s.range_max, limit);
    context.substituted(c.where, "Coordinate", c.name,
                        label(joint, c) + ": its range " + formatNumber(c.range[0]) + " " +
                            formatNumber(c.range[1]) + " is cut to +-" + formatNumber(limit) +
                            " (handexo's bound)");
}

}  // namespace

CoordinateSpec importCoordinate(ImportContext& context, const OsimJoint& joint,
                                const OsimCoordinate& c) {
    CoordinateSpec s;
    s.where = c.where;
    s.name = c.name;
    s.range_min = std::min(c.range[0], c.range[1]);
    s.range_max = std::max(c.range[0], c.range[1]);
    s.default_value = c.default_value;
    s.default_speed = c.default_speed_value;
    s.locked = c.locked;
    s.clamped = c.clamped;
    clampRange(context, joint, c, s);
    if (c.default_value < s.range_min || c.default_value > s.range_max) {
        s.range_min = std::min(s.range_min, c.default_value);
        s.range_max = std::max(s.range_max, c.default_value);
        context.substituted(c.where, "Coordinate", c.name,
                            label(joint, c) + ": its range is widened to its default_value " +
                                formatNumber(c.default_value) +
                                " (handexo asks the default to lie within the range)");
    }
    if (c.locked && c.default_speed_value != 0) {
        s.default_speed = 0;
        context.substituted(c.where, "Coordinate", c.name,
                            label(joint, c) + ": locked, so its default_speed is 0, not " +
                                formatNumber(c.default_speed_value));
    }
    if (c.prescribed)
        context.leftOut(c.where, "Coordinate", c.name,
                        label(joint, c) +
                            ": its prescribed motion is left out (the coordinate is free; a "
                            "study prescribes coordinates with <PrescribedCoordinate>)");
    return s;
}

void setCoordinateFields(CoordinateFields& out, const CoordinateSpec& c) {
    out.coordinate = c.name;
    out.range_min = c.range_min;
    out.range_max = c.range_max;
    out.default_value = c.default_value;
    out.default_speed = c.default_speed;
    out.locked = c.locked;
    out.clamped = c.clamped;
}

}  // namespace handexo::osimport
