// Controllers running inside a Simbody system.

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <map>
#include <memory>

#include "ControllerImpl.h"
#include "handexo/base/XmlModel.h"
#include "handexo/controllers/Controller.h"
#include "handexo/controllers/Controllers.h"
#include "handexo/core/CoreTypes.h"
#include "handexo/core/Model.h"
#include "handexo/core/ModelOutputs.h"
#include "handexo/core/SystemBuilder.h"
#include "handexo/devices/DeviceTypes.h"
#include "handexo/devices/LoadCell.h"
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
std::string rig(const std::string& ring, const std::string& controller,
                const std::string& partInertia = "1e-4") {
    return "<handexo version=\"1\">\n"
           "<Body name=\"part\" mass=\"0.01\" inertia=\"" +
           partInertia + " " + partInertia + " " + partInertia +
           " 0 0 0\"/>\n"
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
// a soft ring on a heavy part (below): the part turns by ~1e-8 of its deflection in 0.2 s, so
// the ring force stays the step the deflection gave it
const char* kSoftRing = "stiffness=\"10 10 10\" damping=\"0 0 0\"";
const char* kHeavy = "1e4";  // kg m^2, the most a Body takes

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
    std::map<std::string, std::vector<double>> out;
    for (const BoundOutput& b : bindOutputsOf(model, "adm")) {
        out[b.name].resize(b.width());
        b.calc(t, out[b.name].data());
    }
    EXPECT_EQ(out.size(), 9u);
    EXPECT_EQ(out.at("desired_angle")[0], report.desiredAngle);
    EXPECT_EQ(out.at("torque")[0], report.torque);
    const char* names[] = {"point_x",       "point_y",       "point_z",
                           "point_speed_x", "point_speed_y", "point_speed_z"};
    for (int i = 0; i < 6; ++i) EXPECT_EQ(out.at(names[i])[0], report.states[i]) << names[i];
    EXPECT_NE(out.at("point_speed_y")[0], 0);  // the ring pushed the point
    // the force the law acted on: the raw reading (no filter, continuous), in ground
    const auto cell = model.findComponentAs<LoadCell>("load_cell")->bind(model);
    const auto reading = cell.sensorToGround(t, cell.calcReadingWithoutNoise(t));
    for (int i = 0; i < 3; ++i) {
        EXPECT_EQ(out.at("force_used")[i], report.force[i]);
        EXPECT_EQ(report.force[i], reading[i]);
    }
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

namespace {

// a model run to each of `times`, returning what `probe` reads at each
struct Trace {
    std::vector<double> q, u;                   // the motor angle and speed
    std::vector<ControllerReport> reports;      // the controller's
    std::vector<std::array<double, 3>> forces;  // the reading without noise, ground
};

Trace run(const std::string& xml, const std::vector<double>& times, double deflect = 0.01,
          double accuracy = 1e-9, bool implicit = false) {
    const auto r = registry();
    Model model(readModelString(xml, r), r);
    const auto c = model.findComponentAs<Controller>("c")->bind(model);
    const auto cell = model.findComponentAs<LoadCell>("load_cell")->bind(model);
    SimTK::State s = model.initialState();
    s.updQ()[0] = deflect;  // deflect the ring after the controller started: a step in force
    std::unique_ptr<SimTK::Integrator> owned;
    if (implicit)
        owned = std::make_unique<SimTK::CPodesIntegrator>(model.system());
    else
        owned = std::make_unique<SimTK::RungeKuttaMersonIntegrator>(model.system());
    SimTK::Integrator& integrator = *owned;
    integrator.setAccuracy(accuracy);
    SimTK::TimeStepper stepper(model.system(), integrator);
    stepper.initialize(s);
    Trace out;
    for (double t : times) {
        stepper.stepTo(t);
        const SimTK::State& now = integrator.getState();
        model.system().realize(now, SimTK::Stage::Velocity);
        out.q.push_back(now.getQ()[0]);
        out.u.push_back(now.getU()[0]);
        out.reports.push_back(c.calcReport(now));
        out.forces.push_back(cell.sensorToGround(now, cell.calcReadingWithoutNoise(now)));
    }
    return out;
}

std::string controller(const std::string& type, const std::string& attributes) {
    return "<" + type + " name=\"c\" ring_gear=\"motor_angle\" gear_ratio=\"1\" " + attributes +
           "/>";
}

std::string inputErrorOf(const std::string& xml) {
    const auto r = registry();
    try {
        Model model(readModelString(xml, r, "m.xml"), r);
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

}  // namespace

TEST(RingAdmittanceController, ParsesWithTheAdmittanceParametersAndTheFilter) {
    const auto r = registry();
    const ModelSpec spec = readModelString(
        rig("", controller("RingAdmittanceController",
                           "m=\"0.2\" c=\"0.03\" kp=\"0.5\" kd=\"0.01\" force_cutoff=\"20\"")),
        r);
    const auto& c = dynamic_cast<const RingAdmittanceControllerSpec&>(*spec.find("c"));
    EXPECT_EQ(c.m, 0.2);
    EXPECT_EQ(c.c, 0.03);
    EXPECT_EQ(c.kp, 0.5);
    EXPECT_EQ(c.kd, 0.01);
    EXPECT_EQ(c.force_cutoff, 20);
    EXPECT_EQ(RingAdmittanceControllerSpec().force_cutoff, 0);  // raw by default
    Model model(spec, r);
    EXPECT_EQ(model.stateParameterNames("c"), (std::vector<std::string>{"m", "c", "kp", "kd"}));
    std::vector<std::string> outputs;
    for (const BoundOutput& b : bindOutputsOf(model, "c")) outputs.push_back(b.name);
    EXPECT_EQ(outputs, (std::vector<std::string>{"desired_angle", "torque", "force_used",
                                                 "path_angle", "path_speed"}));
}

TEST(RingAdmittanceController, BadValuesAreRejectedByName) {
    for (const auto& [type, attribute, message] : std::vector<std::array<std::string, 3>>{
             {"RingAdmittanceController", "force_cutoff=\"-1\"", "force_cutoff must be in [0, "},
             {"AdmittanceController", "force_cutoff=\"2e12\"", "force_cutoff must be in [0, "},
             {"PassiveController", "force_cutoff=\"x\"", "force_cutoff"},
             {"RingAdmittanceController", "m=\"0\"", "m must be in [1e-06, "},
             {"RingAdmittanceController", "c=\"-0.1\"", "c must be in [0, "},
             {"RingAdmittanceController", "kp=\"-1\"", "kp must be in [0, "},
             {"RingAdmittanceController", "kd=\"-1\"", "kd must be in [0, "},
             {"RingAdmittanceController", "mass=\"1\"", "unknown attribute 'mass'"}}) {
        const std::string error = inputErrorOf(rig("", controller(type, attribute)));
        EXPECT_NE(error.find(type), std::string::npos) << attribute << ": " << error;
        EXPECT_NE(error.find(message), std::string::npos) << attribute << ": " << error;
    }
}

TEST(RingAdmittanceController, ARingOnItsGearsAxisIsTheModelsErrorAtTheControllersLine) {
    // the ring centre on the pin's axis (z): no path for the virtual point to move along
    std::string xml = rig("", controller("RingAdmittanceController", ""));
    const std::string station = "ring_location=\"0.03 0 0\"";
    xml.replace(xml.find(station), station.size(), "ring_location=\"0 0 0.01\"");
    const std::string error = inputErrorOf(xml);
    EXPECT_NE(error.find("m.xml:"), std::string::npos) << error;
    EXPECT_NE(error.find("RingAdmittanceController 'c'"), std::string::npos) << error;
    EXPECT_NE(error.find("the ring centre lies on its gear's axis"), std::string::npos) << error;
}

TEST(RingAdmittanceController, IntegratesItsLawWithTheRingForce) {
    // a part too heavy to move: the ring force is the step the deflection gave, constant in
    // ground; with kp = 0 the virtual point runs along the path under it. The Simbody run is
    // then the law integrated alone (RK4) with that force, to the integrator's tolerance.
    const std::string xml =
        rig(kSoftRing, controller("RingAdmittanceController", "m=\"0.01\" c=\"0.02\" kp=\"0\""),
            kHeavy);
    const std::vector<double> times{0.05, 0.1, 0.2};
    const Trace simbody = run(xml, times, 0.01, 1e-12);
    const auto force = simbody.reports[0].force;
    EXPECT_GT(std::hypot(force[0], force[1]), 1e-3);  // the ring pulls (N)
    for (std::size_t i = 0; i < times.size(); ++i) {
        EXPECT_NEAR(simbody.q[i], 0.01, 1e-9);  // still
        for (int j = 0; j < 3; ++j)
            EXPECT_NEAR(simbody.reports[i].force[j], force[j], 1e-6 * std::abs(force[1]));
    }
    // the law alone: the rig's circle (z axis, radius 0.03 m, ratio 1)
    RingKinematics k;
    k.ring = {0.03, 0, 0};
    k.ratio = 1;
    const RingAdmittanceLaw law;
    const double p[] = {0.01, 0.02, 0, 0};
    double x[] = {0, 0}, t = 0;  // where the controller started: the assembly's angle
    const double h = 1e-5;
    ControlInputs in;
    in.force = force;
    auto f = [&](const double* y, double* dy) { law.calcStateDerivatives(in, k, p, y, dy); };
    for (std::size_t i = 0; i < times.size(); ++i) {
        for (; t < times[i] - h / 2; t += h) {
            double k1[2], k2[2], k3[2], k4[2], y[2];
            f(x, k1);
            for (int j = 0; j < 2; ++j) y[j] = x[j] + h / 2 * k1[j];
            f(y, k2);
            for (int j = 0; j < 2; ++j) y[j] = x[j] + h / 2 * k2[j];
            f(y, k3);
            for (int j = 0; j < 2; ++j) y[j] = x[j] + h * k3[j];
            f(y, k4);
            for (int j = 0; j < 2; ++j) x[j] += h / 6 * (k1[j] + 2 * k2[j] + 2 * k3[j] + k4[j]);
        }
        EXPECT_GT(std::abs(x[0]), 1e-3) << "it moved";
        EXPECT_NEAR(simbody.reports[i].states[0], x[0], 1e-6 * std::abs(x[0]));
        EXPECT_NEAR(simbody.reports[i].states[1], x[1], 1e-6 * std::abs(x[1]));
        EXPECT_EQ(simbody.reports[i].desiredAngle, simbody.reports[i].states[0]);
    }
}

TEST(Controller, AForceCutoffOfZeroAddsNoStateAndOneAboveZeroAFilter) {
    const auto r = registry();
    auto zCount = [&](const std::string& type, const std::string& attributes) {
        Model model(readModelString(rig("", controller(type, attributes)), r), r);
        return model.initialState().getNZ();
    };
    // the rig's own z states (the controller's are counted on top of them)
    const int rig = zCount("PassiveController", "");
    EXPECT_EQ(zCount("AdmittanceController", "") - rig, 6);
    EXPECT_EQ(zCount("AdmittanceController", "force_cutoff=\"0\"") - rig, 6);
    EXPECT_EQ(zCount("AdmittanceController", "force_cutoff=\"5\"") - rig, 9);
    EXPECT_EQ(zCount("RingAdmittanceController", "force_cutoff=\"5\"") - rig, 5);
    // sampled, the filter is a discrete variable
    EXPECT_EQ(zCount("RingAdmittanceController", "force_cutoff=\"5\" sample_rate=\"155\"") - rig,
              0);
    // a law that does not read the force ignores it
    EXPECT_EQ(zCount("PassiveController", "force_cutoff=\"5\"") - rig, 0);
}

TEST(Controller, ASampledFilterAboveAnyRateIsTheRawReadingBitForBit) {
    // alpha = 1 - exp(-2 pi 1e12 / 155) rounds to 1: F_f = 1 F + 0 F_f = F exactly
    const std::vector<double> times{0.03, 0.1, 0.2};
    for (const char* type : {"AdmittanceController", "RingAdmittanceController"})
        for (const char* delay : {"0", "0.0129"}) {  // and two samples late
            const std::string common = std::string("m=\"0.01\" c=\"0.01\" kp=\"1\" ") +
                                       "sample_rate=\"155\" delay=\"" + delay + "\"";
            const Trace raw = run(rig("", controller(type, common)), times);
            const Trace filtered =
                run(rig("", controller(type, common + " force_cutoff=\"1e12\"")), times);
            for (std::size_t i = 0; i < times.size(); ++i) {
                EXPECT_EQ(raw.q[i], filtered.q[i]) << type << " " << delay << " " << times[i];
                EXPECT_EQ(raw.u[i], filtered.u[i]);
                EXPECT_EQ(raw.reports[i].states, filtered.reports[i].states);
                EXPECT_EQ(raw.reports[i].torque, filtered.reports[i].torque);
                EXPECT_EQ(raw.reports[i].force, filtered.reports[i].force);
            }
            EXPECT_NE(raw.q.back(), 0.01);  // the loop moved the motor
        }
}

TEST(Controller, AContinuousFilterWithAHighCutoffApproachesTheRawReading) {
    // the filter lags the reading by 1 / (2 pi fc): the run's difference from the raw run
    // shrinks as 1 / fc, until it is lost in the integrator's tolerance. A cut-off that high
    // makes the filter stiff, so an implicit integrator (CPodes) runs it, as the studies do (it
    // reports taking many steps to follow the deflection's step in force at 1e9 Hz)
    const std::vector<double> times{0.05, 0.1};
    const std::string common = "m=\"0.01\" c=\"0.01\" kp=\"1\"";
    for (const char* type : {"AdmittanceController", "RingAdmittanceController"}) {
        const Trace raw = run(rig("", controller(type, common)), times, 0.01, 1e-9, true);
        std::vector<double> gaps;
        for (const char* fc : {"1e4", "1e6", "1e9"}) {
            const Trace f = run(rig("", controller(type, common + " force_cutoff=\"" + fc + "\"")),
                                times, 0.01, 1e-9, true);
            double gap = 0;
            for (std::size_t i = 0; i < times.size(); ++i)
                gap = std::max(gap, std::abs(f.q[i] - raw.q[i]));
            gaps.push_back(gap);
        }
        EXPECT_GT(std::abs(raw.q[1] - 0.01), 1e-3) << type;  // the loop moved the motor
        EXPECT_GT(gaps[0] / gaps[1], 50) << type;            // 100 times the cut-off
        EXPECT_LT(gaps[0] / gaps[1], 200) << type;
        // 1e9 Hz: a lag of 0.16 ns, the difference the integrator's (accuracy 1e-9 on an angle
        // of 0.01 rad)
        EXPECT_LT(gaps[2], 1e-8) << type;
        EXPECT_LT(gaps[2], gaps[1] / 10) << type;
    }
}

TEST(Controller, TheFiltersStepResponseIsFirstOrder) {
    // a heavy part: the deflection after the start is a step in a constant force F; the
    // filter started at the assembly's zero reading
    const double fc = 10;
    const std::string heavy = kHeavy, law = "m=\"0.01\" c=\"0.01\" kp=\"0\" force_cutoff=\"10\"";
    // continuous: F_f(t) = F (1 - exp(-2 pi fc t))
    const std::vector<double> times{0.005, 0.01, 0.02, 0.05};
    const Trace c =
        run(rig(kSoftRing, controller("AdmittanceController", law), heavy), times, 0.01, 1e-12);
    for (std::size_t i = 0; i < times.size(); ++i)
        for (int j = 0; j < 3; ++j)
            EXPECT_NEAR(c.reports[i].force[j],
                        c.forces[i][j] * (1 - std::exp(-2 * M_PI * fc * times[i])),
                        1e-6 * std::abs(c.forces[i][1]) + 1e-15)
                << times[i];
    EXPECT_GT(std::abs(c.forces[0][1]), 1e-3);
    // sampled at 100 Hz (samples at 0, 0.01, ...): after k samples F_f = F (1 - (1 - alpha)^k),
    // alpha = 1 - exp(-2 pi fc / rate)
    const double rate = 100, alpha = 1 - std::exp(-2 * M_PI * fc / rate);
    const std::vector<double> between{0.005, 0.015, 0.035, 0.095};
    const Trace s =
        run(rig(kSoftRing, controller("AdmittanceController", law + " sample_rate=\"100\""), heavy),
            between);
    for (std::size_t i = 0; i < between.size(); ++i) {
        const int samples = int(std::floor(between[i] * rate)) + 1;
        for (int j = 0; j < 3; ++j)
            EXPECT_NEAR(s.reports[i].force[j], s.forces[i][j] * (1 - std::pow(1 - alpha, samples)),
                        1e-6 * std::abs(s.forces[i][1]) + 1e-15)
                << between[i];
    }
}
