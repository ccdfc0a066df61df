#include <gtest/gtest.h>

#include "CoreTestUtil.h"
#include "handexo/core/SystemBuilder.h"
#include "handexo/core/WeldJoint.h"

using namespace handexo;

TEST(WeldJoint, FixesTheChildWithoutAddingMobilities) {
    const auto r = test::coreRegistry();
    const std::string xml = test::modelXml(
        "<Gravity name=\"g\"/>\n"
        "<Body name=\"b\" mass=\"1\" inertia=\"1e-3 1e-3 1e-3 0 0 0\"/>\n"
        "<WeldJoint name=\"w\" parent=\"ground\" child=\"b\" location_in_parent=\"1 0 0\" "
        "orientation_in_parent_deg=\"0 0 90\" location_in_child=\"0 1 0\"/>\n"
        "<Marker name=\"p\" body=\"b\" location=\"1 1 0\"/>");
    Model m(readModelString(xml, r), r);
    EXPECT_EQ(m.initialState().getNU(), 0);
    const SimTK::Vec3 p = m.built().calcStationLocation(m.initialState(), "p");
    // (1,1,0) - (0,1,0) = (1,0,0) in B, turned 90 deg about z = (0,1,0), plus (1,0,0)
    EXPECT_LT((p - SimTK::Vec3(1, 1, 0)).norm(), 1e-15) << p;
}
