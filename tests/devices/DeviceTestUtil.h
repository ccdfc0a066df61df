#pragma once
// Helpers shared by the device tests: a registry and small inline models.

#include <string>

#include "TestSupport.h"
#include "handexo/base/Registry.h"
#include "handexo/base/XmlModel.h"
#include "handexo/core/CoreTypes.h"
#include "handexo/core/Model.h"
#include "handexo/devices/DeviceTypes.h"

namespace handexo::test {

inline Registry deviceRegistry() {
    Registry r;
    registerCoreTypes(r);
    registerDeviceTypes(r);
    return r;
}

/// Three equal gears on a welded base, each with an off-axis centre of mass so gravity (in the
/// gear plane) makes them swing; the motor gear is coupled to the index gear and that to the thumb.
inline std::string threeGears(const std::string& extra = "") {
    return modelXml(
        "<Gravity name=\"g\" acceleration=\"0 0 -9.81\"/>\n"
        "<Body name=\"base\" mass=\"0.1\" inertia=\"1e-5 1e-5 1e-5 0 0 0\"/>\n"
        "<WeldJoint name=\"mount\" parent=\"ground\" child=\"base\"/>\n"
        "<Body name=\"motor_gear\" mass=\"0.005\" center_of_mass=\"0.003 0 0\" "
        "inertia=\"1e-7 2e-7 1e-7 0 0 0\"/>\n"
        "<PinJoint name=\"p0\" parent=\"base\" child=\"motor_gear\" axis=\"0 1 0\" "
        "location_in_parent=\"-0.012 0 0\" coordinate=\"motor_angle\"/>\n"
        "<Body name=\"index_part\" mass=\"0.0295\" center_of_mass=\"0.02 0 0\" "
        "inertia=\"6.11e-6 5.56e-5 5.58e-5 0 0 0\"/>\n"
        "<PinJoint name=\"p1\" parent=\"base\" child=\"index_part\" axis=\"0 1 0\" "
        "coordinate=\"index_angle\"/>\n"
        "<Body name=\"thumb_part\" mass=\"0.0064\" center_of_mass=\"0 0 -0.02\" "
        "inertia=\"9.2e-7 6.51e-6 6.43e-6 0 0 0\"/>\n"
        "<PinJoint name=\"p2\" parent=\"base\" child=\"thumb_part\" axis=\"0 1 0\" "
        "location_in_parent=\"0 0 -0.012\" coordinate=\"thumb_angle\" default_value=\"0\"/>\n"
        "<GearTrain name=\"gears\">\n"
        "  <Mesh driver=\"motor_angle\" driven=\"index_angle\" ratio=\"-1\"/>\n"
        "  <Mesh driver=\"index_angle\" driven=\"thumb_angle\" ratio=\"-1\"/>\n"
        "</GearTrain>\n" +
        extra);
}

}  // namespace handexo::test
