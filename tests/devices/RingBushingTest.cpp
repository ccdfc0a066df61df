#include <gtest/gtest.h>

#include "DeviceTestUtil.h"
#include "handexo/core/StateVariables.h"
#include "handexo/core/SystemBuilder.h"
#include "handexo/devices/RingBushing.h"

using namespace handexo;

namespace {
// a welded ring body and a finger on a pin about z through the origin; the ring's centre sits
// 3 cm along x, its frame turned 30 deg about z (x along the finger, which points 30 deg up)
const char* kRingOnPin =
    "<Body name=\"ring\" mass=\"0.03\" inertia=\"1e-5 1e-5 1e-5 0 0 0\"/>\n"
    "<WeldJoint name=\"w\" parent=\"ground\" child=\"ring\"/>\n"
    "<Body name=\"finger\" mass=\"0.0155\" center_of_mass=\"0.02 0 0\" "
    "inertia=\"6.5e-7 2.9e-6 2.8e-6 0 0 0\"/>\n"
    "<PinJoint name=\"mcp\" parent=\"ground\" child=\"finger\" axis=\"0 0 1\"/>\n"
    "<RingBushing name=\"bushing\" ring_body=\"ring\" finger_body=\"finger\" "
    "ring_location=\"0.03 0 0\" ring_orientation_deg=\"0 0 30\"/>";

// Flicks the finger (its mcp at 3 rad/s) and integrates 0.5 s, expecting the energy of the
// system plus what the bushing dissipated to stay put; returns the dissipated energy and the
// largest |value| of coordinate `watched`.
std::pair<double, double> expectEnergyBalance(const Model& m, const std::string& watched) {
    const auto handle = m.findComponentAs<RingBushing>("bushing")->bind(m);
    SimTK::State s = m.initialState();
    s.updU()[m.built().uIndex(s, "mcp")] = 3.0;
    SimTK::RungeKuttaMersonIntegrator integrator(m.system());
    integrator.setAccuracy(1e-10);
    SimTK::TimeStepper stepper(m.system(), integrator);
    stepper.initialize(s);
    auto total = [&](const SimTK::State& x) {
        m.system().realize(x, SimTK::Stage::Acceleration);
        return m.system().calcEnergy(x) + handle.calcOutputs(x).dissipatedEnergy;
    };
    const double e0 = total(integrator.getState());
    double largest = 0;
    for (int k = 1; k <= 50; ++k) {
        stepper.stepTo(0.01 * k);
        EXPECT_NEAR(total(integrator.getState()), e0, 1e-6 * std::abs(e0)) << "t = " << 0.01 * k;
        largest = std::max(largest,
                           std::abs(m.built().getCoordinateValue(integrator.getState(), watched)));
    }
    return {handle.calcOutputs(integrator.getState()).dissipatedEnergy, largest};
}
}  // namespace

TEST(RingBushing, StartsUndeflectedAtTheAssembly) {
    const auto r = test::deviceRegistry();
    Model m(readModelString(test::modelXml(kRingOnPin), r), r);
    const auto out =
        m.findComponentAs<RingBushing>("bushing")->bind(m).calcOutputs(m.initialState());
    for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(out.deflection[i], 0, 1e-16);
        EXPECT_NEAR(out.forceInRing[i], 0, 1e-12);
    }
}

TEST(RingBushing, ForceIsTheClosedFormOfEquationTwo) {
    const auto r = test::deviceRegistry();
    Model m(readModelString(test::modelXml(kRingOnPin), r), r);
    const auto handle = m.findComponentAs<RingBushing>("bushing")->bind(m);
    SimTK::State s = m.initialState();
    const double q = 0.1, w = 2.0;
    s.updQ()[0] = q;
    s.updU()[0] = w;
    m.system().realize(s, SimTK::Stage::Velocity);
    const auto out = handle.calcOutputs(s);
    // the finger point starts at p0 = (0.03, 0, 0) and turns by q about z
    const SimTK::Vec3 p0(0.03, 0, 0), p(0.03 * std::cos(q), 0.03 * std::sin(q), 0);
    const SimTK::Vec3 v = SimTK::Vec3(0, 0, w) % p;
    const SimTK::Rotation R_GF(30 * M_PI / 180, SimTK::ZAxis);
    const SimTK::Vec3 d = ~R_GF * (p - p0), dDot = ~R_GF * v;
    const SimTK::Vec3 K(500, 10000, 10000), C(80, 200, 200);
    for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(out.deflection[i], d[i], 1e-15);
        EXPECT_NEAR(out.deflectionRate[i], dDot[i], 1e-14);
        EXPECT_NEAR(out.forceInRing[i], K[i] * d[i] + C[i] * dDot[i], 1e-10);
    }
    // ground components are the ring-frame force turned back
    const SimTK::Vec3 fG =
        R_GF * SimTK::Vec3(out.forceInRing[0], out.forceInRing[1], out.forceInRing[2]);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(out.forceInGround[i], fG[i], 1e-12);
    EXPECT_NEAR(out.potentialEnergy, 0.5 * (K[0] * d[0] * d[0] + K[1] * d[1] * d[1]), 1e-15);
    EXPECT_NEAR(out.power, C[0] * dDot[0] * dDot[0] + C[1] * dDot[1] * dDot[1], 1e-12);
    // the finger feels -f at its station: the pin's generalized force is -(r x f) . z
    m.system().realize(s, SimTK::Stage::Dynamics);
    const SimTK::Vector_<SimTK::SpatialVec>& bodyForces =
        m.system().getRigidBodyForces(s, SimTK::Stage::Dynamics);
    SimTK::Vector mobility;
    m.matter().multiplyBySystemJacobianTranspose(s, bodyForces, mobility);
    EXPECT_NEAR(mobility[0], -(p % fG)[2], 1e-12);
}

TEST(RingBushing, EnergyIsConservedWithTheDissipationCounted) {
    const auto r = test::deviceRegistry();
    // both bodies free on pins, under gravity, so the bushing stores, dissipates and moves both
    const std::string xml = test::modelXml(
        "<Gravity name=\"g\" acceleration=\"0 -9.81 0\"/>\n"
        "<Body name=\"ring\" mass=\"0.03\" center_of_mass=\"0.02 0 0\" "
        "inertia=\"6e-6 5.6e-5 5.6e-5 0 0 0\"/>\n"
        "<PinJoint name=\"gear\" parent=\"ground\" child=\"ring\" location_in_parent=\"-0.01 0.02 "
        "0\" "
        "axis=\"0 0 1\"/>\n"
        "<Body name=\"finger\" mass=\"0.0155\" center_of_mass=\"0.02 0 0\" "
        "inertia=\"6.5e-7 2.9e-6 2.8e-6 0 0 0\"/>\n"
        "<PinJoint name=\"mcp\" parent=\"ground\" child=\"finger\" axis=\"0.1 0 1\"/>\n"
        "<RingBushing name=\"bushing\" ring_body=\"ring\" finger_body=\"finger\" "
        "ring_location=\"0.04 -0.02 0\" ring_orientation_deg=\"5 0 10\"/>");
    Model m(readModelString(xml, r), r);
    const auto [dissipated, turned] = expectEnergyBalance(m, "gear");
    EXPECT_GT(dissipated, 0.1 * (0.5 * 2.9e-6 * 9)) << "the dampers should have taken energy";
    EXPECT_GT(turned, 0.01) << "the finger should have turned the ring";
}

TEST(RingBushing, EnergyIsConservedOnAGearedRing) {
    // the ring on a geared follower (GearTrain form="reduced"): its force reaches the driver
    // through the gears, the follower's inertia and weight through the driver
    const auto r = test::deviceRegistry();
    const std::string xml = test::modelXml(
        "<Gravity name=\"g\" acceleration=\"0 -9.81 0\"/>\n"
        "<Body name=\"drive\" mass=\"0.005\" inertia=\"1e-7 1e-7 2e-7 0 0 0\"/>\n"
        "<PinJoint name=\"drive_pin\" parent=\"ground\" child=\"drive\" "
        "location_in_parent=\"-0.02 0.02 0\" axis=\"0 0 1\" coordinate=\"theta\"/>\n"
        "<Body name=\"ring\" mass=\"0.03\" center_of_mass=\"0.02 0 0\" "
        "inertia=\"6e-6 5.6e-5 5.6e-5 0 0 0\"/>\n"
        "<PinJoint name=\"gear\" parent=\"ground\" child=\"ring\" location_in_parent=\"-0.01 "
        "0.02 0\" axis=\"0 0 1\" coordinate=\"phi\"/>\n"
        "<GearTrain name=\"gears\" form=\"reduced\">\n"
        "  <Mesh driver=\"theta\" driven=\"phi\" ratio=\"-1.5\"/>\n"
        "</GearTrain>\n"
        "<Body name=\"finger\" mass=\"0.0155\" center_of_mass=\"0.02 0 0\" "
        "inertia=\"6.5e-7 2.9e-6 2.8e-6 0 0 0\"/>\n"
        "<PinJoint name=\"mcp\" parent=\"ground\" child=\"finger\" axis=\"0.1 0 1\"/>\n"
        "<RingBushing name=\"bushing\" ring_body=\"ring\" finger_body=\"finger\" "
        "ring_location=\"0.04 -0.02 0\" ring_orientation_deg=\"5 0 10\"/>");
    Model m(readModelString(xml, r), r);
    ASSERT_TRUE(m.built().frame("ring").isFollower());
    const auto [dissipated, turned] = expectEnergyBalance(m, "phi");
    EXPECT_GT(dissipated, 0);
    EXPECT_GT(turned, 0.01) << "the finger should have turned the geared ring";
}

TEST(RingBushing, PowersOnRingAndFingerSumToTheEnergyRate) {
    // f on the ring and -f on the finger: their powers sum to -(dV/dt + dissipated power),
    // with dV/dt by central differences along the motion (the finger turning at u)
    const auto r = test::deviceRegistry();
    Model m(readModelString(test::modelXml(kRingOnPin), r), r);
    const auto handle = m.findComponentAs<RingBushing>("bushing")->bind(m);
    const double q = 0.2, u = 1.5, h = 1e-6;
    auto at = [&](double angle) {
        SimTK::State s = m.initialState();
        s.updQ()[0] = angle;
        s.updU()[0] = u;
        m.system().realize(s, SimTK::Stage::Velocity);
        return handle.calcOutputs(s);
    };
    const RingBushingOutputs o = at(q);
    const double dVdt = (at(q + h * u).potentialEnergy - at(q - h * u).potentialEnergy) / (2 * h);
    EXPECT_GT(o.power, 0);
    EXPECT_NEAR(o.powerOnRing, 0, 1e-15);  // the ring is welded
    EXPECT_LT(o.powerOnFinger, 0);         // the ring resists the finger
    EXPECT_NEAR(o.powerOnRing + o.powerOnFinger, -(dVdt + o.power), 1e-8 * o.power);
}

TEST(RingBushing, StiffnessAndDampingAreStateParameters) {
    const auto r = test::deviceRegistry();
    Model m(readModelString(test::modelXml(kRingOnPin), r), r);
    const auto handle = m.findComponentAs<RingBushing>("bushing")->bind(m);
    SimTK::State s = m.initialState();
    s.updQ()[0] = 0.1;
    m.setStateParameter(s, "bushing", "stiffness", {1000, 20000, 20000});
    m.setStateParameter(s, "bushing", "damping", {0, 0, 0});
    m.system().realize(s, SimTK::Stage::Velocity);
    const auto doubled = handle.calcOutputs(s);
    SimTK::State t = m.initialState();
    t.updQ()[0] = 0.1;
    m.system().realize(t, SimTK::Stage::Velocity);
    const auto base = handle.calcOutputs(t);
    EXPECT_NEAR(doubled.forceInRing[0], 2 * base.forceInRing[0], 1e-12);
    EXPECT_NEAR(doubled.forceInRing[1], 2 * base.forceInRing[1], 1e-12);
}

TEST(RingBushing, RejectsNegativeConstants) {
    const auto r = test::deviceRegistry();
    std::string xml = kRingOnPin;
    xml.replace(xml.find("ring_orientation_deg"), 0, "stiffness=\"-1 0 0\" ");
    EXPECT_NE(
        test::inputErrorOf([&] { Model m(readModelString(test::modelXml(xml), r, "b.xml"), r); })
            .find("b.xml:6: error: RingBushing 'bushing': stiffness numbers must each be in "
                  "[0, 1e+08] N/m (number 1 is -1)"),
        std::string::npos);
}

TEST(RingBushing, StateAttributesActAsARebuiltModelWould) {
    // one built system with the constants set in the State == a system built with them
    const auto r = test::deviceRegistry();
    const ModelSpec spec = readModelString(test::modelXml(kRingOnPin), r);
    ModelSpec edited = spec;
    setAttribute(r, *edited.upd("bushing"), "stiffness", "100 2000 3000");
    setAttribute(r, *edited.upd("bushing"), "damping", "1 20 30");
    Model shared(spec, r), rebuilt(edited, r);
    const RingBushing& bushing = *shared.findComponentAs<RingBushing>("bushing");
    EXPECT_EQ(shared.stateParameterNames("bushing"),
              (std::vector<std::string>{"stiffness", "damping"}));
    SimTK::State a = shared.initialState(), b = rebuilt.initialState();
    shared.applyStateParameters(*edited.find("bushing"), a);
    for (SimTK::State* s : {&a, &b}) {
        s->updQ()[0] = 0.1;
        s->updU()[0] = 2.0;
    }
    shared.system().realize(a, SimTK::Stage::Velocity);
    rebuilt.system().realize(b, SimTK::Stage::Velocity);
    const Vec3 fa = bushing.bind(shared).calcOutputs(a).forceInRing;
    const Vec3 fb =
        rebuilt.findComponentAs<RingBushing>("bushing")->bind(rebuilt).calcOutputs(b).forceInRing;
    for (int i = 0; i < 3; ++i) EXPECT_DOUBLE_EQ(fa[i], fb[i]);
    EXPECT_GT(std::abs(fa[0]) + std::abs(fa[1]), 0.0);
    // a spec of another type is refused
    auto wrong = edited.find("mcp")->clone();
    wrong->name = "bushing";
    EXPECT_THROW(shared.applyStateParameters(*wrong, a), std::invalid_argument);
}
