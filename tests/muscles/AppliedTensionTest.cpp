// The State-held tension of a muscle: default, set/get, independence of states.

#include <gtest/gtest.h>

#include "MuscleTestSupport.h"
#include "handexo/muscles/AppliedTension.h"
#include "handexo/muscles/HillMuscle.h"
#include "handexo/muscles/MusclePath.h"

namespace handexo {
namespace {

const char* kModel = R"(<handexo version="1">
  <Body name="arm" mass="1" inertia="0.01 0.01 0.01 0 0 0"/>
  <PinJoint name="elbow" parent="ground" child="arm" axis="0 0 1"/>
  <HillMuscle name="a" max_isometric_force="100" optimal_fiber_length="0.1" tendon_slack_length="0.1">
    <PathPoint body="ground" location="0.2 0 0"/>
    <PathPoint body="arm" location="0 -0.3 0"/>
  </HillMuscle>
  <HillMuscle name="b" max_isometric_force="100" optimal_fiber_length="0.1" tendon_slack_length="0.1">
    <PathPoint body="ground" location="-0.2 0 0"/>
    <PathPoint body="arm" location="0 -0.3 0"/>
  </HillMuscle>
</handexo>)";

TEST(AppliedTension, IsZeroByDefault) {
    const Registry r = test::muscleRegistry();
    const auto model = test::buildModel(kModel, r);
    const AppliedTension t = model->findComponentAs<HillMuscle>("a")->bindTension(*model);
    EXPECT_TRUE(t.isBound());
    EXPECT_EQ(t.get(model->initialState()), 0.0);
}

TEST(AppliedTension, SetsOneMuscleInOneState) {
    const Registry r = test::muscleRegistry();
    const auto model = test::buildModel(kModel, r);
    const AppliedTension a = model->findComponentAs<HillMuscle>("a")->bindTension(*model);
    const AppliedTension b = model->findComponentAs<HillMuscle>("b")->bindTension(*model);
    SimTK::State s1 = model->initialState(), s2 = model->initialState();
    a.set(s1, 42.0);
    EXPECT_EQ(a.get(s1), 42.0);
    EXPECT_EQ(b.get(s1), 0.0);
    EXPECT_EQ(a.get(s2), 0.0);
    EXPECT_EQ(a.get(model->initialState()), 0.0);
}

TEST(AppliedTension, SettingInvalidatesDynamics) {
    const Registry r = test::muscleRegistry();
    const auto model = test::buildModel(kModel, r);
    const AppliedTension a = model->findComponentAs<HillMuscle>("a")->bindTension(*model);
    SimTK::State s = model->initialState();
    model->system().realize(s, SimTK::Stage::Dynamics);
    a.set(s, 5.0);
    EXPECT_LT(s.getSystemStage(), SimTK::Stage::Dynamics);
    EXPECT_GE(s.getSystemStage(), SimTK::Stage::Velocity);
}

TEST(AppliedTension, RampIsContinuousInTimeAndEndsAtItsTarget) {
    const Registry r = test::muscleRegistry();
    const auto model = test::buildModel(kModel, r);
    const AppliedTension a = model->findComponentAs<HillMuscle>("a")->bindTension(*model);
    SimTK::State s = model->initialState();
    s.setTime(1.0);
    a.set(s, 10.0);
    a.rampTo(s, 30.0, 0.5);
    EXPECT_DOUBLE_EQ(a.get(s), 10.0);  // no jump where the ramp starts
    s.setTime(1.25);
    EXPECT_DOUBLE_EQ(a.get(s), 20.0);
    s.setTime(2.0);
    EXPECT_DOUBLE_EQ(a.get(s), 30.0);  // then held
    // a new ramp mid-way starts from the value there
    s.setTime(1.1);
    a.rampTo(s, 0.0, 0.1);
    EXPECT_DOUBLE_EQ(a.get(s), 14.0);
    s.setTime(1.15);
    EXPECT_NEAR(a.get(s), 7.0, 1e-12);
    EXPECT_THROW(a.rampTo(s, 1.0, 0.0), std::invalid_argument);
}

TEST(AppliedTension, AppliedForceFollowsTheRamp) {
    // the generalized force on the elbow is r T at every time of the ramp
    const Registry r = test::muscleRegistry();
    const auto model = test::buildModel(kModel, r);
    const HillMuscle& muscle = *model->findComponentAs<HillMuscle>("a");
    const AppliedTension a = muscle.bindTension(*model);
    const MusclePath path = muscle.bindPath(*model);
    SimTK::State s = model->initialState();
    a.rampTo(s, 8.0, 1.0);
    for (double t : {0.0, 0.25, 0.5, 1.0, 2.0}) {
        s.setTime(t);
        model->system().realize(s, SimTK::Stage::Dynamics);
        PathGeometry g;
        path.calcGeometry(s, g, false);
        const double expected = g.momentArms[0] * 8.0 * std::min(t, 1.0);
        SimTK::Vector Q;
        model->matter().multiplyBySystemJacobianTranspose(
            s, model->system().getRigidBodyForces(s, SimTK::Stage::Dynamics), Q);
        EXPECT_NEAR(Q[0], expected, 1e-12) << "t = " << t;
    }
}

TEST(AppliedTension, UnboundHandleThrows) {
    const Registry r = test::muscleRegistry();
    const auto model = test::buildModel(kModel, r);
    SimTK::State s = model->initialState();
    const AppliedTension unbound;
    EXPECT_FALSE(unbound.isBound());
    EXPECT_THROW(unbound.set(s, 1.0), std::logic_error);
    EXPECT_THROW(unbound.get(s), std::logic_error);
    EXPECT_THROW(unbound.rampTo(s, 1.0, 1.0), std::logic_error);
}

}  // namespace
}  // namespace handexo
