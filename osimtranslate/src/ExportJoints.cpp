// handexo joints as OpenSim's: each with its frames and coordinates; a pin, slider or two-axis
// joint whose axes OpenSim's fixed-axis joint does not have becomes a CustomJoint of the same
// motion.

#include <cmath>
#include <tuple>

#include "ExportContext.h"
#include "ExportFunctions.h"
#include "handexo/core/BallJoint.h"
#include "handexo/core/CustomJoint.h"
#include "handexo/core/FreeJoint.h"
#include "handexo/core/GimbalJoint.h"
#include "handexo/core/PinJoint.h"
#include "handexo/core/PlanarJoint.h"
#include "handexo/core/SliderJoint.h"
#include "handexo/core/TwoAxisJoint.h"
#include "handexo/core/WeldJoint.h"

namespace handexo::osimexport {

namespace {

OsimMotionType motionOf(MotionType m) {
    switch (m) {
        case MotionType::Rotational:
            return OsimMotionType::Rotational;
        case MotionType::Translational:
            return OsimMotionType::Translational;
        case MotionType::Coupled:
            return OsimMotionType::Coupled;
    }
    return OsimMotionType::Undefined;
}

OsimCoordinate exportCoordinate(const JointCoordinate& q) {
    OsimCoordinate c;
    c.name = q.name;
    c.default_value = q.defaultValue;
    c.default_speed_value = q.defaultSpeed;
    c.range = {q.rangeMin, q.rangeMax};
    c.locked = q.locked;
    c.clamped = q.clamped;
    c.motion_type = motionOf(q.motion);
    return c;
}

OsimJoint frames(OsimJointType type, const Component& joint, const JointFrames& f) {
    OsimJoint j;
    j.type = type;
    j.name = joint.name();
    j.parent = {f.parent, f.location_in_parent, f.orientation_in_parent};
    j.child = {f.child, f.location_in_child, f.orientation_in_child};
    return j;
}

Vec3 unit(const Vec3& v) {
    const double n = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    return {v[0] / n, v[1] / n, v[2] / n};
}

// six axes, idle but for `moving` (index, axis, coordinate): each an identity of its coordinate
OsimJoint customOf(OsimJoint j, const std::vector<std::tuple<int, Vec3, std::string>>& moving) {
    static const char* names[6] = {"rotation1",    "rotation2",    "rotation3",
                                   "translation1", "translation2", "translation3"};
    j.type = OsimJointType::Custom;
    j.spatial_transform.resize(6);
    for (int k = 0; k < 6; ++k) {
        OsimTransformAxis& a = j.spatial_transform[std::size_t(k)];
        a.name = names[k];
        a.axis = {0, 0, 0};
        a.axis[std::size_t(k % 3)] = 1;
        a.function = OsimFunction::constant(0);
    }
    for (const auto& [k, axis, coordinate] : moving) {
        OsimTransformAxis& a = j.spatial_transform[std::size_t(k)];
        a.axis = unit(axis);
        a.coordinates = {coordinate};
        a.function = OsimFunction::linear(1, 0);
    }
    return j;
}

bool isAxis(const Vec3& v, int k) {
    const Vec3 u = unit(v);
    return u[std::size_t(k)] == 1;
}

OsimJoint exportPin(const PinJoint& pin) {
    OsimJoint j = frames(OsimJointType::Pin, pin, pin.spec());
    if (!isAxis(pin.spec().axis, 2)) j = customOf(j, {{0, pin.spec().axis, pin.coordinateName()}});
    j.coordinates = {exportCoordinate(pin.jointCoordinate())};
    return j;
}

OsimJoint exportSlider(const SliderJoint& slider) {
    OsimJoint j = frames(OsimJointType::Slider, slider, slider.spec());
    const std::string q = slider.jointCoordinate().name;
    if (!isAxis(slider.spec().axis, 0)) j = customOf(j, {{3, slider.spec().axis, q}});
    j.coordinates = {exportCoordinate(slider.jointCoordinate())};
    return j;
}

OsimJoint exportTwoAxis(const TwoAxisJoint& joint) {
    const auto& s = joint.spec();
    OsimJoint j = frames(OsimJointType::Universal, joint, s);
    if (!isAxis(s.first_axis, 0) || !isAxis(s.second_axis, 1))
        j = customOf(j, {{0, s.first_axis, joint.firstCoordinateName()},
                         {1, s.second_axis, joint.secondCoordinateName()}});
    j.coordinates = {exportCoordinate(joint.firstCoordinate()),
                     exportCoordinate(joint.secondCoordinate())};
    return j;
}

template <class J>
OsimJoint exportFixed(OsimJointType type, const J& joint) {
    OsimJoint j = frames(type, joint, joint.spec());
    for (const JointCoordinate& q : joint.coordinates())
        j.coordinates.push_back(exportCoordinate(q));
    return j;
}

OsimJoint exportCustom(const CustomJoint& joint) {
    OsimJoint j = frames(OsimJointType::Custom, joint, joint.spec());
    for (const TransformAxisSpec& a : joint.spec().axes) {
        OsimTransformAxis t;
        t.name = a.name;
        t.axis = a.axis;
        if (!a.coordinate.empty()) t.coordinates = {a.coordinate};
        if (!a.functions.empty())
            t.function = exportFunction(a.functions.front());
        else
            t.function =
                a.coordinate.empty() ? OsimFunction::constant(0) : OsimFunction::linear(1, 0);
        j.spatial_transform.push_back(t);
    }
    for (const JointCoordinate& q : joint.coordinates())
        j.coordinates.push_back(exportCoordinate(q));
    return j;
}

bool exportJoint(const Component& c, OsimJoint& j) {
    if (const auto* p = dynamic_cast<const PinJoint*>(&c)) return j = exportPin(*p), true;
    if (const auto* s = dynamic_cast<const SliderJoint*>(&c)) return j = exportSlider(*s), true;
    if (const auto* t = dynamic_cast<const TwoAxisJoint*>(&c)) return j = exportTwoAxis(*t), true;
    if (const auto* w = dynamic_cast<const WeldJoint*>(&c))
        return j = frames(OsimJointType::Weld, *w, w->spec()), true;
    if (const auto* b = dynamic_cast<const BallJoint*>(&c))
        return j = exportFixed(OsimJointType::Ball, *b), true;
    if (const auto* g = dynamic_cast<const GimbalJoint*>(&c))
        return j = exportFixed(OsimJointType::Gimbal, *g), true;
    if (const auto* p = dynamic_cast<const PlanarJoint*>(&c))
        return j = exportFixed(OsimJointType::Planar, *p), true;
    if (const auto* f = dynamic_cast<const FreeJoint*>(&c))
        return j = exportFixed(OsimJointType::Free, *f), true;
    if (const auto* k = dynamic_cast<const CustomJoint*>(&c)) return j = exportCustom(*k), true;
    return false;
}

}  // namespace

void exportJoints(ExportContext& context) {
    for (const auto& c : context.model().components()) {
        OsimJoint j;
        if (!exportJoint(*c, j)) continue;
        context.osim().joints.push_back(j);
        context.done(*c);
    }
}

}  // namespace handexo::osimexport
