#include <gtest/gtest.h>

#include "CoreTestUtil.h"
#include "handexo/core/PinJoint.h"
#include "handexo/core/SystemBuilder.h"

using namespace handexo;

namespace {
// Rodrigues: v turned by q about unit axis k
SimTK::Vec3 rotate(const SimTK::Vec3& v, const SimTK::UnitVec3& k, double q) {
    return v * std::cos(q) + SimTK::cross(k, v) * std::sin(q) +
           k * SimTK::dot(k, v) * (1 - std::cos(q));
}
}  // namespace

TEST(PinJoint, TurnsTheChildAboutTheGivenAxisThroughTheJointCentre) {
    const auto r = test::coreRegistry();
    const std::string xml = test::modelXml(
        "<Body name=\"b\" mass=\"1\" inertia=\"1e-3 1e-3 1e-3 0 0 0\"/>\n"
        "<PinJoint name=\"j\" parent=\"ground\" child=\"b\" location_in_parent=\"0.1 0.2 0.3\" "
        "location_in_child=\"0 0.05 0\" axis=\"0.99750615 -0.03949601 0.05849401\"/>\n"
        "<Marker name=\"p\" body=\"b\" location=\"0.01 -0.04 0.002\"/>");
    Model m(readModelString(xml, r), r);
    SimTK::State s = m.initialState();
    const double q = 0.7;
    s.updQ()[0] = q;
    m.system().realize(s, SimTK::Stage::Position);
    const SimTK::Vec3 p = m.built().calcStationLocation(s, "p");
    const SimTK::UnitVec3 k(0.99750615, -0.03949601, 0.05849401);
    // the child point relative to the joint centre, turned about k
    const SimTK::Vec3 expected =
        SimTK::Vec3(0.1, 0.2, 0.3) + rotate(SimTK::Vec3(0.01, -0.04 - 0.05, 0.002), k, q);
    EXPECT_LT((p - expected).norm(), 1e-14);
}

TEST(PinJoint, OrientationInParentTurnsTheJointFrame) {
    const auto r = test::coreRegistry();
    // axis z of a frame turned 90 deg about x is ground -y
    const std::string xml = test::modelXml(
        "<Body name=\"b\" mass=\"1\" inertia=\"1e-3 1e-3 1e-3 0 0 0\"/>\n"
        "<PinJoint name=\"j\" parent=\"ground\" child=\"b\" orientation_in_parent_deg=\"90 0 0\" "
        "axis=\"0 0 1\" default_value_deg=\"90\"/>\n"
        "<Marker name=\"p\" body=\"b\" location=\"1 0 0\"/>");
    Model m(readModelString(xml, r), r);
    const SimTK::Vec3 p = m.built().calcStationLocation(m.initialState(), "p");
    // x of the child turned 90 deg about -y lands on +z
    EXPECT_LT((p - SimTK::Vec3(0, 0, 1)).norm(), 1e-14) << p;
}

TEST(PinJoint, RangeAndDefaultAreChecked) {
    const auto r = test::coreRegistry();
    const std::string xml = test::modelXml(
        "<Body name=\"b\" mass=\"1\"/>\n"
        "<PinJoint name=\"j\" parent=\"ground\" child=\"b\" range_min=\"0\" range_max=\"1\" "
        "default_value=\"2\"/>");
    EXPECT_NE(test::inputErrorOf([&] {
                  Model m(readModelString(xml, r, "m.xml"), r);
              }).find("m.xml:3: error: PinJoint 'j': default_value 2.000000 rad is outside"),
              std::string::npos);
}

TEST(PinJoint, CoordinateNameDefaultsToTheJointName) {
    const auto r = test::coreRegistry();
    const std::string xml = test::modelXml(
        "<Body name=\"b\" mass=\"1\" inertia=\"1 1 1 0 0 0\"/>\n"
        "<PinJoint name=\"j\" parent=\"ground\" child=\"b\"/>");
    Model m(readModelString(xml, r), r);
    EXPECT_TRUE(m.built().hasCoordinate("j"));
}
