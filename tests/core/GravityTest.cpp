#include <gtest/gtest.h>

#include "CoreTestUtil.h"
#include "handexo/core/Gravity.h"
#include "handexo/core/SystemBuilder.h"

using namespace handexo;

namespace {
// a point mass on a horizontal pin at angle q from the hanging position; returns q''
double angularAcceleration(const std::string& gravity, double q) {
    const auto r = test::coreRegistry();
    const std::string xml =
        test::modelXml(gravity +
                       "<Body name=\"bob\" mass=\"2\" center_of_mass=\"0 -0.5 0\"/>\n"
                       "<PinJoint name=\"swing\" parent=\"ground\" child=\"bob\" axis=\"0 0 1\"/>");
    Model m(readModelString(xml, r), r);
    SimTK::State s = m.initialState();
    s.updQ()[0] = q;
    m.system().realize(s, SimTK::Stage::Acceleration);
    return s.getUDot()[0];
}
}  // namespace

TEST(Gravity, PointPendulumFollowsItsClosedForm) {
    // q'' = -(g / L) sin q for a point mass at distance L
    const double q = 0.4;
    EXPECT_NEAR(angularAcceleration("<Gravity name=\"g\" acceleration=\"0 -9.81 0\"/>", q),
                -9.81 / 0.5 * std::sin(q), 1e-12);
}

TEST(Gravity, WithoutGravityNothingAccelerates) {
    EXPECT_EQ(angularAcceleration("", 0.4), 0.0);
}

TEST(Gravity, AlongTheAxisItExertsNoTorque) {
    EXPECT_NEAR(angularAcceleration("<Gravity name=\"g\" acceleration=\"0 0 -9.81\"/>", 0.4), 0.0,
                1e-14);
}
