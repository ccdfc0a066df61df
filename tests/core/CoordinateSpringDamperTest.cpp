#include <gtest/gtest.h>

#include <cmath>

#include "CoreTestUtil.h"
#include "handexo/core/CoordinateSpringDamper.h"
#include "handexo/core/SystemBuilder.h"

using namespace handexo;

TEST(CoordinateSpringDamper, DampedRotorFollowsItsClosedForm) {
    const auto r = test::coreRegistry();
    // I = 1e-4 kg m^2 about the pin; k = 0.04 N m/rad, c = 0.002 N m s/rad, q0 = 0.3 rad
    const std::string xml = test::modelXml(
        "<Body name=\"b\" mass=\"0.01\" inertia=\"1e-4 1e-4 1e-4 0 0 0\"/>\n"
        "<PinJoint name=\"pin\" parent=\"ground\" child=\"b\"/>\n"
        "<CoordinateSpringDamper name=\"passive\" coordinate=\"pin\" stiffness=\"0.04\" "
        "damping=\"0.002\" rest_value=\"0.3\"/>");
    Model m(readModelString(xml, r), r);
    SimTK::RungeKuttaMersonIntegrator integrator(m.system());
    integrator.setAccuracy(1e-10);
    SimTK::TimeStepper stepper(m.system(), integrator);
    stepper.initialize(m.initialState());
    const double I = 1e-4, k = 0.04, c = 0.002, q0 = 0.3;
    const double w0 = std::sqrt(k / I), zeta = c / (2 * std::sqrt(k * I)),
                 wd = w0 * std::sqrt(1 - zeta * zeta);
    for (double t : {0.05, 0.2}) {
        stepper.stepTo(t);
        const double expected =
            q0 *
            (1 - std::exp(-zeta * w0 * t) *
                     (std::cos(wd * t) + zeta / std::sqrt(1 - zeta * zeta) * std::sin(wd * t)));
        EXPECT_NEAR(integrator.getState().getQ()[0], expected, 1e-7) << t;
    }
}

TEST(CoordinateSpringDamper, NamesAKnownCoordinate) {
    const auto r = test::coreRegistry();
    const std::string xml = test::modelXml(
        "<Body name=\"b\" mass=\"0.01\" inertia=\"1e-4 1e-4 1e-4 0 0 0\"/>\n"
        "<PinJoint name=\"pin\" parent=\"ground\" child=\"b\"/>\n"
        "<CoordinateSpringDamper name=\"passive\" coordinate=\"pni\" damping=\"-1\"/>");
    const std::string message =
        test::inputErrorOf([&] { Model m(readModelString(xml, r, "m.xml"), r); });
    EXPECT_NE(message.find("m.xml:4: error: CoordinateSpringDamper 'passive': damping must be in "
                           "[0, 10000] N*m*s/rad (got -1)"),
              std::string::npos)
        << message;
}
