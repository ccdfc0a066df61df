// The Force::Custom a muscle applies: generalized forces r T, action-reaction, power.

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>

#include "MuscleTestSupport.h"
#include "handexo/muscles/HillMuscle.h"

namespace handexo {
namespace {

using test::deg;

SimTK::State handState(const Model& model, double tension, const std::string& muscle) {
    SimTK::State s = model.initialState();
    test::setCoordinate(model, s, "mcp_flexion", deg(18));
    test::setCoordinate(model, s, "mcp_abduction", deg(4));
    test::setCoordinate(model, s, "pip_flexion", deg(10));
    test::setCoordinate(model, s, "cmc_flexion", deg(8));
    test::setCoordinate(model, s, "cmc_abduction", deg(-6));
    model.findComponentAs<HillMuscle>(muscle)->bindTension(model).set(s, tension);
    model.system().realize(s, SimTK::Stage::Velocity);
    return s;
}

TEST(PathTensionForce, GeneralizedForcesAreMomentArmTimesTension) {
    // Q_i = -T dL/dq_i = r_i T about every coordinate, zero about those not spanned
    const Registry r = test::muscleRegistry();
    const auto model = test::loadHand(r);
    const double T = 37.5;
    for (const HillMuscle* muscle : model->componentsOf<HillMuscle>()) {
        const SimTK::State s = handState(*model, T, muscle->name());
        const MusclePath path = muscle->bindPath(*model);
        PathGeometry g;
        path.calcGeometry(s, g, false);
        const SimTK::Vector Q = test::muscleGeneralizedForces(*model, s, muscle->name());
        for (const CoordinateInfo& c : model->built().coordinates()) {
            const int i = path.findCoordinate(c.name);
            const double expected = i < 0 ? 0.0 : g.momentArms[i] * T;
            EXPECT_NEAR(Q[model->built().uIndex(s, c.name)], expected, 1e-12)
                << muscle->name() << " about " << c.name;
        }
    }
}

TEST(PathTensionForce, ForcesAreInternalToThePath) {
    // equal and opposite point forces: no net force or moment on the system
    const Registry r = test::muscleRegistry();
    const auto model = test::loadHand(r);
    for (const HillMuscle* muscle : model->componentsOf<HillMuscle>()) {
        const SimTK::State s = handState(*model, 50.0, muscle->name());
        const SimTK::Force& force =
            model->built().forces().getForce(model->built().forceIndex(muscle->name()));
        SimTK::Vector_<SimTK::SpatialVec> F(model->matter().getNumBodies(),
                                            SimTK::SpatialVec(SimTK::Vec3(0), SimTK::Vec3(0)));
        SimTK::Vector_<SimTK::Vec3> particles(0);
        SimTK::Vector mobility(s.getNU(), 0.0);
        force.calcForceContribution(s, F, particles, mobility);
        SimTK::Vec3 net(0), moment(0);
        for (SimTK::MobilizedBodyIndex b(0); b < model->matter().getNumBodies(); ++b) {
            const SimTK::Vec3 origin = model->matter().getMobilizedBody(b).getBodyOriginLocation(s);
            net += F[b][1];
            moment += F[b][0] + SimTK::cross(origin, F[b][1]);
        }
        EXPECT_LT(net.norm(), 1e-12) << muscle->name();
        EXPECT_LT(moment.norm(), 1e-13) << muscle->name();
        EXPECT_EQ(mobility.norm(), 0.0);
    }
}

TEST(PathTensionForce, PowerIsMinusTensionTimesLengtheningSpeed) {
    const Registry r = test::muscleRegistry();
    const auto model = test::loadHand(r);
    std::mt19937 random(7);
    std::uniform_real_distribution<double> speed(-2.0, 2.0);
    const double T = 20.0;
    for (const HillMuscle* muscle : model->componentsOf<HillMuscle>()) {
        SimTK::State s = handState(*model, T, muscle->name());
        for (int i = 0; i < s.getNU(); ++i) s.updU()[i] = speed(random);
        model->system().realize(s, SimTK::Stage::Velocity);
        const SimTK::Vector Q = test::muscleGeneralizedForces(*model, s, muscle->name());
        const double power = ~Q * s.getU();
        EXPECT_NEAR(power, -T * muscle->bindPath(*model).calcLengtheningSpeed(s), 1e-12)
            << muscle->name();
    }
}

TEST(PathTensionForce, RealizingDynamicsAppliesTheTension) {
    // in a model without gravity, the system's rigid-body forces are the muscle's alone
    const char* xml = R"(<handexo version="1">
  <Body name="arm" mass="1" inertia="0.01 0.01 0.01 0 0 0"/>
  <PinJoint name="elbow" parent="ground" child="arm" location_in_parent="0.01 0.02 0"
            axis="0 0 1" coordinate="q"/>
  <HillMuscle name="m" max_isometric_force="100" optimal_fiber_length="0.1"
              tendon_slack_length="0.1">
    <PathPoint body="ground" location="0.2 0 0.03"/>
    <PathPoint body="arm" location="0 -0.15 0"/>
    <PathPoint body="arm" location="0.01 -0.3 0"/>
  </HillMuscle>
</handexo>)";
    const Registry r = test::muscleRegistry();
    const auto model = test::buildModel(xml, r);
    const HillMuscle& m = *model->findComponentAs<HillMuscle>("m");
    SimTK::State s = model->initialState();
    test::setCoordinate(*model, s, "q", 0.3);
    const double T = 12.0;
    m.bindTension(*model).set(s, T);
    model->system().realize(s, SimTK::Stage::Dynamics);
    SimTK::Vector Q;
    model->matter().multiplyBySystemJacobianTranspose(
        s, model->system().getRigidBodyForces(s, SimTK::Stage::Dynamics), Q);
    PathGeometry g;
    m.bindPath(*model).calcGeometry(s, g, false);
    EXPECT_NEAR(Q[0], g.momentArms[0] * T, 1e-13);
    EXPECT_GT(g.momentArms[0], 0);  // the line passes on the positive side of the pin
}

}  // namespace
}  // namespace handexo
