// Controllers running inside a Simbody system.

#include <gtest/gtest.h>

#include <map>

#include "ControllerImpl.h"
#include "handexo/base/XmlModel.h"
#include "handexo/controllers/Controller.h"
#include "handexo/controllers/Controllers.h"
#include "handexo/core/CoreTypes.h"
#include "handexo/core/Model.h"
#include "handexo/core/ModelOutputs.h"
#include "handexo/core/SystemBuilder.h"
#include "handexo/devices/DeviceTypes.h"
#include "handexo/devices/Motor.h"

using namespace handexo;

namespace {
// a PD loop sampled at the hardware's 155 Hz, on the rig's motor
const char* kSampledPD =
    "<PDController name=\"pd\" ring_gear=\"motor_angle\" gear_ratio=\"1\" kp=\"0.04\" "
    "target_angle=\"0.5\" sample_rate=\"155\"/>";

Registry registry() {
    Registry r;
    registerCoreTypes(r);
    registerDeviceTypes(r);
    registerControllerTypes(r);
    return r;
}

// a gear of inertia I = 1e-4 kg m^2 (the motor and ring part at once) whose ring sits on a welded
// "finger"; `ring` sets the bushing's constants, `controller` the controller element
std::string rig(const std::string& ring, const std::string& controller) {
    return "<handexo version=\"1\">\n"
           "<Body name=\"part\" mass=\"0.01\" inertia=\"1e-4 1e-4 1e-4 0 0 0\"/>\n"
           "<PinJoint name=\"pin\" parent=\"ground\" child=\"part\" coordinate=\"motor_angle\"/>\n"
           "<Body name=\"finger\" mass=\"0.01\" inertia=\"1e-6 1e-6 1e-6 0 0 0\"/>\n"
           "<WeldJoint name=\"w\" parent=\"ground\" child=\"finger\" location_in_parent=\"0.03 0 "
           "0\"/>\n"
           "<Motor name=\"motor\" coordinate=\"motor_angle\"/>\n"
           "<RingBushing name=\"ring\" ring_body=\"part\" finger_body=\"finger\" "
           "ring_location=\"0.03 0 0\" " +
           ring +
           "/>\n"
           "<LoadCell name=\"load_cell\" bushing=\"ring\"/>\n" +
           controller + "\n</handexo>\n";
}

const char* kNoRing = "stiffness=\"0 0 0\" damping=\"0 0 0\"";

double runTo(const Model& model, SimTK::State s, double t) {
    SimTK::RungeKuttaMersonIntegrator integrator(model.system());
    integrator.setAccuracy(1e-10);
    SimTK::TimeStepper stepper(model.system(), integrator);
    stepper.initialize(s);
    stepper.stepTo(t);
    return integrator.getState().getQ()[0];
}

}  // namespace

TEST(PDController, SingleInertiaFollowsTheClosedForm) {
    const auto r = registry();
    Model model(readModelString(rig(kNoRing,
                                    "<PDController name=\"pd\" ring_gear=\"motor_angle\" "
                                    "gear_ratio=\"1\" kp=\"0.04\" kd=\"0.002\" "
                                    "target_angle=\"0.5\"/>"),
                                r),
                r);
    // I q'' + kd q' + kp q = kp q_d: underdamped, w0 = 20 rad/s, zeta = 0.5
    const double I = 1e-4, kp = 0.04, kd = 0.002, qd = 0.5;
    const double w0 = std::sqrt(kp / I), zeta = kd / (2 * std::sqrt(kp * I));
    const double wd = w0 * std::sqrt(1 - zeta * zeta);
    for (double t : {0.05, 0.1, 0.3}) {
        const double expected =
            qd *
            (1 - std::exp(-zeta * w0 * t) *
                     (std::cos(wd * t) + zeta / std::sqrt(1 - zeta * zeta) * std::sin(wd * t)));
        EXPECT_NEAR(runTo(model, model.initialState(), t), expected, 1e-7) << "t = " << t;
    }
}

TEST(PDController, ParametersAreStateValues) {
    const auto r = registry();
    Model model(readModelString(rig(kNoRing,
                                    "<PDController name=\"pd\" ring_gear=\"motor_angle\" "
                                    "gear_ratio=\"1\" kp=\"0.04\" target_angle=\"0.5\"/>"),
                                r),
                r);
    SimTK::State s = model.initialState();
    model.setStateParameter(s, "pd", "kp", {0});
    EXPECT_EQ(model.getStateParameter(s, "pd", "kp"), std::vector<double>{0});
    EXPECT_NEAR(runTo(model, s, 0.2), 0, 1e-12);  // no gain, nothing moves
    EXPECT_THROW(model.setStateParameter(s, "pd", "m", {1}), std::out_of_range);
}

TEST(AdmittanceController, WithTheRingForceOffNothingMoves) {
    const auto r = registry();
    Model model(readModelString(rig(kNoRing,
                                    "<AdmittanceController name=\"adm\" "
                                    "ring_gear=\"motor_angle\" gear_ratio=\"1\" m=\"0.01\" "
                                    "c=\"0.01\" kp=\"1\"/>"),
                                r),
                r);
    EXPECT_NEAR(runTo(model, model.initialState(), 0.5), 0, 1e-12);
}

TEST(AdmittanceController, AHugeMassHoldsTheStartingAngle) {
    const auto r = registry();
    // the ring pulls (a deflected finger would), but the virtual point barely moves
    Model model(readModelString(rig("",
                                    "<AdmittanceController name=\"adm\" ring_gear=\"motor_angle\" "
                                    "gear_ratio=\"1\" m=\"1e9\" c=\"0\" kp=\"1\"/>"),
                                r),
                r);
    SimTK::State s = model.initialState();
    s.updU()[0] = 0.5;  // a push; the bushing then drags the finger's ring back, the PD holds
    SimTK::RungeKuttaMersonIntegrator integrator(model.system());
    integrator.setAccuracy(1e-9);
    SimTK::TimeStepper stepper(model.system(), integrator);
    stepper.initialize(s);
    stepper.stepTo(0.3);
    const auto report =
        model.findComponentAs<Controller>("adm")->bind(model).calcReport(integrator.getState());
    EXPECT_NEAR(report.desiredAngle, 0, 1e-9);
}

TEST(PDController, SampledLoopHoldsTheTorqueBetweenSamples) {
    const auto r = registry();
    Model model(readModelString(rig(kNoRing, kSampledPD), r), r);
    const auto motor = model.findComponentAs<Motor>("motor")->bind(model);
    SimTK::RungeKuttaMersonIntegrator integrator(model.system());
    integrator.setAccuracy(1e-9);
    SimTK::TimeStepper stepper(model.system(), integrator);
    stepper.initialize(model.initialState());
    // two instants inside one sample period see the same torque; a later sample a new one
    stepper.stepTo(1.2 / 155);
    const double a = motor.calcTorques(integrator.getState()).applied;
    stepper.stepTo(1.8 / 155);
    const double b = motor.calcTorques(integrator.getState()).applied;
    stepper.stepTo(2.5 / 155);
    const double c = motor.calcTorques(integrator.getState()).applied;
    EXPECT_DOUBLE_EQ(a, b);
    EXPECT_NE(b, c);
    // the held torque is the PD law at the last sample's angle
    EXPECT_LT(c, 0.04 * 0.5);
}

TEST(AdmittanceController, SampledLoopUsesReadingsDelaySecondsOld) {
    const auto r = registry();
    // the virtual point's speed after a few samples, with and without a two-sample delay
    auto speedsAfter = [&](const std::string& delay) {
        Model model(readModelString(rig("",
                                        "<AdmittanceController name=\"adm\" "
                                        "ring_gear=\"motor_angle\" gear_ratio=\"1\" m=\"0.01\" "
                                        "c=\"0\" kp=\"0\" sample_rate=\"100\" delay=\"" +
                                            delay + "\"/>"),
                                    r),
                    r);
        const auto adm = model.findComponentAs<Controller>("adm")->bind(model);
        SimTK::State s = model.initialState();
        s.updQ()[0] = 0.01;  // deflect the ring: the finger now pulls on it
        SimTK::RungeKuttaMersonIntegrator integrator(model.system());
        integrator.setAccuracy(1e-9);
        SimTK::TimeStepper stepper(model.system(), integrator);
        stepper.initialize(s);
        std::vector<double> speeds;
        for (double t : {0.005, 0.015, 0.025}) {
            stepper.stepTo(t);
            const auto x = adm.calcReport(integrator.getState()).states;
            speeds.push_back(std::sqrt(x[3] * x[3] + x[4] * x[4] + x[5] * x[5]));
        }
        return speeds;
    };
    const auto now = speedsAfter("0"), late = speedsAfter("0.02");
    // the loop samples at t = 0, 0.01, 0.02 s; without delay the point moves from the first
    EXPECT_GT(now[0], 0);
    // two samples late it still sees the assembly's zero force at t = 0 and 0.01 s
    EXPECT_EQ(late[0], 0);
    EXPECT_EQ(late[1], 0);
    // at t = 0.02 s it acts on the reading taken at t = 0, as the undelayed loop did at t = 0
    EXPECT_NEAR(late[2], now[0], 1e-12 * now[0]);
}

TEST(Controller, SamplesFallOnTheNearestDoubleOfKOverRate) {
    // k / rate exactly, so a sample due at a frame time (1.4 s = 217 / 155 s = 1400 / 1000 s) is
    // that frame's double, not one ulp beside it as 217 * (1 / 155) or 1400 * 0.001 can be
    const auto r = registry();
    Model model(readModelString(rig(kNoRing, kSampledPD), r), r);
    const auto& impl = dynamic_cast<const ControllerImpl&>(*model.built().customForce("pd"));
    const ControllerSampler sampler(impl, 155);
    SimTK::State s = model.initialState();
    s.setTime(0);
    EXPECT_EQ(sampler.getNextEventTime(s, true), 0.0);
    EXPECT_EQ(sampler.getNextEventTime(s, false), 1.0 / 155);
    s.setTime(1.39999);
    EXPECT_EQ(sampler.getNextEventTime(s, false), 1400.0 / 1000);
    s.setTime(1.4);
    EXPECT_EQ(sampler.getNextEventTime(s, true), 1.4);
    EXPECT_EQ(sampler.getNextEventTime(s, false), 218.0 / 155);
    for (int k = 0; k < 2000; ++k) {  // never stuck, never skipping a sample
        s.setTime(k / 155.0);
        ASSERT_EQ(sampler.getNextEventTime(s, false), (k + 1) / 155.0) << k;
    }
}

TEST(AdmittanceController, StateAttributesAreItsLawParameters) {
    const auto r = registry();
    const ModelSpec spec = readModelString(
        rig(kNoRing,
            "<AdmittanceController name=\"adm\" ring_gear=\"motor_angle\" gear_ratio=\"1\" "
            "m=\"0.01\" c=\"0.01\" kp=\"1\" kd=\"0\"/>"),
        r);
    ModelSpec edited = spec;
    setAttribute(r, *edited.upd("adm"), "m", "10");
    setAttribute(r, *edited.upd("adm"), "kp", "0.5");
    Model shared(spec, r);
    EXPECT_EQ(shared.stateParameterNames("adm"), (std::vector<std::string>{"m", "c", "kp", "kd"}));
    SimTK::State s = shared.initialState();
    shared.applyStateParameters(*edited.find("adm"), s);
    auto value = [&](const SimTK::State& state, const std::string& p) {
        return shared.getStateParameter(state, "adm", p).front();
    };
    EXPECT_EQ(value(s, "m"), 10.0);
    EXPECT_EQ(value(s, "c"), 0.01);
    EXPECT_EQ(value(s, "kp"), 0.5);
    EXPECT_EQ(value(shared.initialState(), "m"), 0.01);  // its own state only
    auto wrong = edited.find("motor")->clone();
    wrong->name = "adm";
    EXPECT_THROW(shared.applyStateParameters(*wrong, s), std::invalid_argument);
}

TEST(AdmittanceController, OutputsAreItsCommandAndItsLawsStates) {
    // desired_angle, torque and the virtual point by name, as the controller reports them
    const auto r = registry();
    Model model(readModelString(rig("",
                                    "<AdmittanceController name=\"adm\" ring_gear=\"motor_angle\" "
                                    "gear_ratio=\"1\" m=\"0.1\" c=\"0.01\" kp=\"1\"/>"),
                                r),
                r);
    SimTK::State s = model.initialState();
    s.updU()[0] = 0.5;
    SimTK::RungeKuttaMersonIntegrator integrator(model.system());
    SimTK::TimeStepper stepper(model.system(), integrator);
    stepper.initialize(s);
    stepper.stepTo(0.05);
    const SimTK::State& t = integrator.getState();
    model.system().realize(t, SimTK::Stage::Velocity);
    const ControllerReport report =
        model.findComponentAs<Controller>("adm")->bind(model).calcReport(t);
    std::map<std::string, double> out;
    for (const BoundOutput& b : bindOutputsOf(model, "adm")) b.calc(t, &out[b.name]);
    EXPECT_EQ(out.size(), 8u);
    EXPECT_EQ(out.at("desired_angle"), report.desiredAngle);
    EXPECT_EQ(out.at("torque"), report.torque);
    const char* names[] = {"point_x",       "point_y",       "point_z",
                           "point_speed_x", "point_speed_y", "point_speed_z"};
    for (int i = 0; i < 6; ++i) EXPECT_EQ(out.at(names[i]), report.states[i]) << names[i];
    EXPECT_NE(out.at("point_speed_y"), 0);  // the ring pushed the point
    // the motor's outputs: its torque is the controller's, within the limit
    double torque;
    bindOutput(model, "motor.torque", {}, "", "").calc(t, &torque);
    EXPECT_EQ(torque, report.torque);
}

TEST(Controller, TheRingGearIsTheJointCarryingTheLoadCellsRing) {
    // without ring_gear, the pin whose child carries the load cell's ring: here the motor's own
    const auto r = registry();
    Model model(readModelString(rig(kNoRing, "<PassiveController name=\"c\"/>"), r), r);
    EXPECT_EQ(model.findComponentAs<Controller>("c")->ringGear(), "motor_angle");
}
