#include <gtest/gtest.h>

#include "CoreTestUtil.h"
#include "handexo/core/Body.h"
#include "handexo/core/SystemBuilder.h"

using namespace handexo;

TEST(Body, InertiaMustBePhysical) {
    EXPECT_EQ(inertiaProblem({0, 0, 0, 0, 0, 0}), "");
    EXPECT_EQ(inertiaProblem({1e-6, 2e-6, 2.5e-6, 1e-7, 0, 0}), "");
    EXPECT_NE(inertiaProblem({1, 1, -1, 0, 0, 0}).find("positive definite"), std::string::npos);
    EXPECT_NE(inertiaProblem({1, 1, 3, 0, 0, 0}).find("triangle inequality"), std::string::npos);
    // large products make a diagonal-positive matrix indefinite
    EXPECT_NE(inertiaProblem({1, 1, 1, 2, 0, 0}).find("positive definite"), std::string::npos);
}

TEST(Body, MassPropertiesShiftInertiaToTheBodyOrigin) {
    BodySpec s;
    s.name = "b";
    s.mass = 2;
    s.center_of_mass = {0.1, 0, 0};
    s.inertia = {1e-3, 2e-3, 2e-3, 0, 0, 0};
    const SimTK::MassProperties mp = Body(s).massProperties();
    EXPECT_DOUBLE_EQ(mp.getMass(), 2);
    // parallel axis theorem: Iyy about the origin = Iyy_c + m d^2
    EXPECT_NEAR(mp.getInertia().getMoments()[1], 2e-3 + 2 * 0.01, 1e-15);
    EXPECT_NEAR(mp.getInertia().getMoments()[0], 1e-3, 1e-15);
}

TEST(Body, ValidationReportsTheBodyAndLine) {
    const auto r = test::coreRegistry();
    const std::string xml = test::modelXml(
        "<Body name=\"bad\" mass=\"1\" inertia=\"1 1 -1 0 0 0\"/>\n"
        "<WeldJoint name=\"w\" parent=\"ground\" child=\"bad\"/>");
    const std::string message =
        test::inputErrorOf([&] { Model m(readModelString(xml, r, "m.xml"), r); });
    EXPECT_NE(message.find("m.xml:2: error: Body 'bad': inertia must be positive definite"),
              std::string::npos)
        << message;
}
