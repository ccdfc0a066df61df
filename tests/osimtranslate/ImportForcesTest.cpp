// OpenSim's CoordinateLimitForce in handexo's SI units: the same generalized force as OpenSim's
// own formula in degrees; a CoordinateActuator is left out.

#include <cmath>

#include "ImportTestSupport.h"
#include "handexo/core/CoordinateLimitForce.h"

namespace handexo::test {
namespace {

const char* kLimit =
    "<CoordinateLimitForce name=\"limit\"><coordinate>q</coordinate>"
    "<upper_stiffness>5</upper_stiffness><upper_limit>40</upper_limit>"
    "<lower_stiffness>2</lower_stiffness><lower_limit>-30</lower_limit>"
    "<damping>0.01</damping><transition>5</transition></CoordinateLimitForce>";

// OpenSim's force, with its limits, stiffness and damping per degree (CoordinateLimitForce.cpp):
// K (N m/deg) times the excursion in degrees, the damping times the speed in deg/s
double openSimTorque(double qDeg, double qdotDeg) {
    const auto step = [](double x) {
        x = std::min(1.0, std::max(0.0, x));
        return x * x * x * (10 - 15 * x + 6 * x * x);
    };
    const double su = step((qDeg - 40) / 5), sl = step((-30 - qDeg) / 5);
    return -5 * su * (qDeg - 40) + 2 * sl * (-30 - qDeg) - 0.01 * (su + sl) * qdotDeg;
}

TEST(ImportForces, ALimitOnARotationActsAsOpenSimsInDegrees) {
    const ImportedModel m = importText(
        osim40600(osimBody("b"), osimJoint("PinJoint", "j", "b", osimCoordinate("q")), kLimit));
    const auto* limit = m.spec.findAs<CoordinateLimitForceSpec>("limit");
    ASSERT_TRUE(limit);
    const double deg = M_PI / 180;
    for (double qDeg : {-40.0, -32.0, 0.0, 41.0, 43.0, 50.0})
        for (double qdotDeg : {0.0, 20.0}) {
            const double tau = calcCoordinateLimit(*limit, qDeg * deg, qdotDeg * deg).force;
            EXPECT_NEAR(tau, openSimTorque(qDeg, qdotDeg), 1e-12) << qDeg << " " << qdotDeg;
        }
}

TEST(ImportForces, ALimitOnATranslationKeepsItsUnits) {
    const ImportedModel m = importText(
        osim40600(osimBody("b"), osimJoint("SliderJoint", "j", "b", osimCoordinate("q")), kLimit));
    const auto* limit = m.spec.findAs<CoordinateLimitForceSpec>("limit");
    ASSERT_TRUE(limit);
    EXPECT_EQ(limit->upper_limit, 40);
    EXPECT_EQ(limit->upper_stiffness, 5);
    EXPECT_EQ(limit->transition, 5);
}

TEST(ImportForces, ACoordinateActuatorIsLeftOutAtItsLine) {
    const ImportedModel m = importText(osim40600(
        osimBody("b"), osimJoint("PinJoint", "j", "b", osimCoordinate("q")),
        "<CoordinateActuator name=\"drive\"><coordinate>q</coordinate></CoordinateActuator>"));
    const auto left = notesOf(m.notes, TranslationNoteKind::LeftOut);
    ASSERT_EQ(left.size(), 1u);
    EXPECT_EQ(left[0].str().rfind("m.osim:", 0), 0u) << left[0].str();
    EXPECT_NE(left[0].str().find("CoordinateActuator 'drive'"), std::string::npos);
}

}  // namespace
}  // namespace handexo::test
