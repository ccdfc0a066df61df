// The State-held tension of a muscle: default, set/get, independence of states.

#include <gtest/gtest.h>

#include "MuscleTestSupport.h"
#include "handexo/muscles/AppliedTension.h"
#include "handexo/muscles/HillMuscle.h"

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

TEST(AppliedTension, UnboundHandleThrows) {
    const Registry r = test::muscleRegistry();
    const auto model = test::buildModel(kModel, r);
    SimTK::State s = model->initialState();
    const AppliedTension unbound;
    EXPECT_FALSE(unbound.isBound());
    EXPECT_THROW(unbound.set(s, 1.0), std::logic_error);
    EXPECT_THROW(unbound.get(s), std::logic_error);
}

}  // namespace
}  // namespace handexo
