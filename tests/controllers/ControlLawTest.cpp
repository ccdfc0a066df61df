#include <gtest/gtest.h>

#include <cmath>

#include "handexo/controllers/ControlLaw.h"

using namespace handexo;

namespace {
RingKinematics tiltedCircle() {
    RingKinematics k;
    const double n = std::sqrt(0.01 + 1);
    k.axis = {0.1 / n, 1 / n, 0};
    k.centre = {0.01, -0.02, 0.03};
    k.ring = {0.04, -0.02, 0.01};
    k.ratio = -1;
    return k;
}
}  // namespace

TEST(RingKinematics, InverseKinematicsUndoesTheForwardMap) {
    const RingKinematics k = tiltedCircle();
    for (double theta : {-0.7, -0.1, 0.0, 0.3, 1.2}) {
        EXPECT_NEAR(k.motorAngleClosestTo(k.ringAt(theta), 0.0), theta, 1e-12);
        // a point pushed off the circle along the axis projects to the same angle
        auto x = k.ringAt(theta);
        for (int i = 0; i < 3; ++i) x[i] += 0.005 * k.axis[i];
        EXPECT_NEAR(k.motorAngleClosestTo(x, theta), theta, 1e-12);
    }
    // the ring stays on its circle: distance to the axis is constant
    const auto a = k.ringAt(0), b = k.ringAt(0.9);
    auto radius = [&](const std::array<double, 3>& p) {
        const std::array<double, 3> r{p[0] - k.centre[0], p[1] - k.centre[1], p[2] - k.centre[2]};
        const double along = r[0] * k.axis[0] + r[1] * k.axis[1] + r[2] * k.axis[2];
        return std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2] - along * along);
    };
    EXPECT_NEAR(radius(a), radius(b), 1e-15);
}

TEST(PDLaw, IsEquationOne) {
    const PDLaw law;
    ControlInputs in;
    in.motorAngle = 0.1;
    in.motorSpeed = -0.5;
    const double p[] = {2.0, 0.3, 0.25};
    const ControlOutputs out = law.calcOutputs(in, {}, p, nullptr);
    EXPECT_DOUBLE_EQ(out.torque, 2.0 * (0.25 - 0.1) - 0.3 * -0.5);
    EXPECT_DOUBLE_EQ(out.desiredAngle, 0.25);
}

TEST(AdmittanceLaw, VirtualPointObeysItsEquationOfMotion) {
    const AdmittanceLaw law;
    ControlInputs in;
    in.force = {1.0, -2.0, 0.5};
    const double p[] = {0.1, 0.4, 1, 0};  // m, c, kp, kd
    const double x[] = {0, 0, 0, 0.2, 0.1, -0.3};
    double xDot[6];
    law.calcStateDerivatives(in, p, x, xDot);
    for (int i = 0; i < 3; ++i) {
        EXPECT_DOUBLE_EQ(xDot[i], x[3 + i]);
        EXPECT_DOUBLE_EQ(xDot[3 + i], (in.force[i] - 0.4 * x[3 + i]) / 0.1);
    }
}

TEST(AdmittanceLaw, SampledStepApproachesTheTerminalVelocityWithoutOvershoot) {
    // constant force: v -> F / c; the semi-implicit step is stable even for dt >> m / c
    const AdmittanceLaw law;
    ControlInputs in;
    in.force = {1.0, 0, 0};
    const double p[] = {0.001, 1.0, 1, 0};
    double x[6] = {0, 0, 0, 0, 0, 0};
    double previous = 0;
    for (int k = 0; k < 200; ++k) {
        law.step(in, p, 1.0 / 155, x);
        EXPECT_LE(x[3], 1.0 + 1e-12);
        EXPECT_GE(x[3], previous);
        previous = x[3];
    }
    EXPECT_NEAR(x[3], 1.0, 1e-9);
}

TEST(AdmittanceLaw, StartsAtRestAtTheRingCentre) {
    const AdmittanceLaw law;
    const RingKinematics k = tiltedCircle();
    ControlInputs in;
    in.motorAngle = 0.2;
    const double p[] = {0.01, 0.01, 1, 0};
    const auto x = law.initialStates(k, in, p);
    const auto ring = k.ringAt(0.2);
    for (int i = 0; i < 3; ++i) {
        EXPECT_DOUBLE_EQ(x[i], ring[i]);
        EXPECT_DOUBLE_EQ(x[3 + i], 0);
    }
    // at its start the desired angle is the current one: no torque
    EXPECT_NEAR(law.calcOutputs(in, k, p, x.data()).torque, 0, 1e-12);
}

TEST(ControlLaw, LawsThatSayTheyIgnoreTheForceDo) {
    // readsForce() == false lets the controller skip the load cell: the outputs must not change
    const PassiveLaw passive;
    const PDLaw pd;
    const AdmittanceLaw admittance;
    EXPECT_FALSE(passive.readsForce());
    EXPECT_FALSE(pd.readsForce());
    EXPECT_TRUE(admittance.readsForce());
    ControlInputs quiet, pushed;
    quiet.motorAngle = pushed.motorAngle = 0.2;
    quiet.motorSpeed = pushed.motorSpeed = -0.4;
    pushed.force = {3, -2, 1};
    const double p[] = {2.0, 0.3, 0.25};
    for (const ControlLaw* law :
         {static_cast<const ControlLaw*>(&passive), static_cast<const ControlLaw*>(&pd)}) {
        const ControlOutputs a = law->calcOutputs(quiet, {}, p, nullptr);
        const ControlOutputs b = law->calcOutputs(pushed, {}, p, nullptr);
        EXPECT_EQ(a.torque, b.torque);
        EXPECT_EQ(a.desiredAngle, b.desiredAngle);
    }
}
