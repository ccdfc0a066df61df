// OpenSim joints as handexo's joint elements, each with its frames and coordinates.

#include <cmath>

#include "ImportContext.h"
#include "ImportCoordinates.h"
#include "ImportFunctions.h"
#include "handexo/core/BallJoint.h"
#include "handexo/core/CustomJoint.h"
#include "handexo/core/FreeJoint.h"
#include "handexo/core/GimbalJoint.h"
#include "handexo/core/PinJoint.h"
#include "handexo/core/PlanarJoint.h"
#include "handexo/core/SliderJoint.h"
#include "handexo/core/TwoAxisJoint.h"
#include "handexo/core/WeldJoint.h"

namespace handexo::osimport {

namespace {

template <class S>
S& addJoint(ImportContext& context, const OsimJoint& j) {
    S& s = context.add<S>(osimJointTypeName(j.type), j.name, j.where);
    s.parent = j.parent.body;
    s.child = j.child.body;
    s.location_in_parent = j.parent.translation;
    s.orientation_in_parent = j.parent.orientation;
    s.location_in_child = j.child.translation;
    s.orientation_in_child = j.child.orientation;
    return s;
}

std::vector<CoordinateSpec> coordinatesOf(ImportContext& context, const OsimJoint& j) {
    std::vector<CoordinateSpec> out;
    for (const OsimCoordinate& c : j.coordinates) out.push_back(importCoordinate(context, j, c));
    return out;
}

// OpenSim's PinJoint turns about F's z, its SliderJoint moves along F's x
template <class S>
void importOneCoordinateJoint(ImportContext& context, const OsimJoint& j, const Vec3& axis) {
    S& s = addJoint<S>(context, j);
    s.axis = axis;
    setCoordinateFields(s, coordinatesOf(context, j).at(0));
}

// UniversalJoint: about F's x, then the new y
void importUniversal(ImportContext& context, const OsimJoint& j) {
    auto& s = addJoint<TwoAxisJointSpec>(context, j);
    const std::vector<CoordinateSpec> c = coordinatesOf(context, j);
    s.first_axis = {1, 0, 0};
    s.second_axis = {0, 1, 0};
    s.first_coordinate = c.at(0).name;
    s.first_range_min = c[0].range_min;
    s.first_range_max = c[0].range_max;
    s.first_default_value = c[0].default_value;
    s.first_default_speed = c[0].default_speed;
    s.first_locked = c[0].locked;
    s.first_clamped = c[0].clamped;
    s.second_coordinate = c.at(1).name;
    s.second_range_min = c[1].range_min;
    s.second_range_max = c[1].range_max;
    s.second_default_value = c[1].default_value;
    s.second_default_speed = c[1].default_speed;
    s.second_locked = c[1].locked;
    s.second_clamped = c[1].clamped;
}

template <class S>
void importFixedCoordinateJoint(ImportContext& context, const OsimJoint& j) {
    addJoint<S>(context, j).coordinates = coordinatesOf(context, j);
}

// an axis that never moves: no coordinate, and no function or a constant 0
bool isIdle(const OsimTransformAxis& a) {
    return a.coordinates.empty() &&
           (a.function.typeAsRead.empty() ||
            (a.function.type == OsimFunctionType::Constant && a.function.value == 0));
}

// an axis that follows its one coordinate as it is: f(q) = q
bool isIdentity(const OsimTransformAxis& a) {
    const OsimFunction& f = a.function;
    return a.coordinates.size() == 1 && f.type == OsimFunctionType::LinearFunction &&
           f.coefficients.size() == 2 && f.coefficients[0] == 1 && f.coefficients[1] == 0;
}

TransformAxisSpec importAxis(const OsimJoint& j, const OsimTransformAxis& a) {
    const std::string user = "CustomJoint '" + j.name + "' " + a.name;
    if (a.coordinates.size() > 1)
        throw InputError(a.where, "TransformAxis", a.name,
                         user + " follows " + std::to_string(a.coordinates.size()) +
                             " coordinates; handexo's transform axes follow one at most");
    TransformAxisSpec s;
    s.where = a.where;
    s.name = a.name;
    s.axis = a.axis;
    if (!a.coordinates.empty()) s.coordinate = a.coordinates.front();
    // no function in the file: OpenSim's identity of a coordinate, or its constant 0 without one
    // (handexo's rules for an axis without a <Function>)
    // a written constant 0 (no coordinate) or identity (one) is the same: files of some versions
    // write it, others leave it out
    const bool written = !a.function.typeAsRead.empty();
    if (written && !isIdle(a) && !isIdentity(a))
        s.functions.push_back(importFunction(a.function, user));
    return s;
}

bool colinear(const Vec3& a, const Vec3& b) {
    const double n = std::sqrt((a[0] * a[0] + a[1] * a[1] + a[2] * a[2]) *
                               (b[0] * b[0] + b[1] * b[1] + b[2] * b[2]));
    const Vec3 c{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
    return std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]) < 1e-5 * n;
}

// OpenSim gives idle axes independent directions (SpatialTransform::constructIndependentAxes),
// as a turn or shift of 0 about any axis is none: an idle axis colinear with another of its kind
// (rotations 0-2, translations 3-5) takes the first of x, y, z that is not
void makeIdleAxesIndependent(const OsimJoint& j, std::vector<TransformAxisSpec>& axes) {
    for (std::size_t first : {std::size_t(0), std::size_t(3)}) {
        std::vector<Vec3> accepted;
        for (std::size_t i = first; i < first + 3 && i < axes.size(); ++i)
            if (!isIdle(j.spatial_transform[i])) accepted.push_back(axes[i].axis);
        for (std::size_t i = first; i < first + 3 && i < axes.size(); ++i) {
            if (!isIdle(j.spatial_transform[i])) continue;
            for (const Vec3& candidate :
                 {axes[i].axis, Vec3{1, 0, 0}, Vec3{0, 1, 0}, Vec3{0, 0, 1}}) {
                bool free = true;
                for (const Vec3& a : accepted) free = free && !colinear(a, candidate);
                if (!free) continue;
                axes[i].axis = candidate;
                accepted.push_back(candidate);
                break;
            }
        }
    }
}

bool isUsed(const OsimJoint& j, const std::string& coordinate) {
    for (const OsimTransformAxis& a : j.spatial_transform)
        for (const std::string& c : a.coordinates)
            if (c == coordinate) return true;
    return false;
}

void importCustom(ImportContext& context, const OsimJoint& j) {
    auto& s = addJoint<CustomJointSpec>(context, j);
    for (const OsimTransformAxis& a : j.spatial_transform) s.axes.push_back(importAxis(j, a));
    makeIdleAxesIndependent(j, s.axes);
    for (const OsimCoordinate& c : j.coordinates) {
        if (isUsed(j, c.name)) {
            s.coordinates.push_back(importCoordinate(context, j, c));
        } else {
            context.leftOut(c.where, "Coordinate", c.name,
                            "CustomJoint '" + j.name +
                                "': no transform axis follows this coordinate, so it moves "
                                "nothing; left out");
        }
    }
}

void importJoint(ImportContext& context, const OsimJoint& j) {
    switch (j.type) {
        case OsimJointType::Weld:
            addJoint<WeldJointSpec>(context, j);
            break;
        case OsimJointType::Pin:
            importOneCoordinateJoint<PinJointSpec>(context, j, {0, 0, 1});
            break;
        case OsimJointType::Slider:
            importOneCoordinateJoint<SliderJointSpec>(context, j, {1, 0, 0});
            break;
        case OsimJointType::Universal:
            importUniversal(context, j);
            break;
        case OsimJointType::Ball:
            importFixedCoordinateJoint<BallJointSpec>(context, j);
            break;
        case OsimJointType::Gimbal:
            importFixedCoordinateJoint<GimbalJointSpec>(context, j);
            break;
        case OsimJointType::Planar:
            importFixedCoordinateJoint<PlanarJointSpec>(context, j);
            break;
        case OsimJointType::Free:
            importFixedCoordinateJoint<FreeJointSpec>(context, j);
            break;
        case OsimJointType::Custom:
            importCustom(context, j);
            break;
    }
}

}  // namespace

void importJoints(ImportContext& context) {
    for (const OsimJoint& j : context.model().joints) importJoint(context, j);
}

}  // namespace handexo::osimport
