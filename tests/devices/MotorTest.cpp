#include <gtest/gtest.h>

#include "DeviceTestUtil.h"
#include "handexo/core/SystemBuilder.h"
#include "handexo/devices/Motor.h"
#include "handexo/devices/MotorCommand.h"

using namespace handexo;

namespace {

// a test command source: a constant torque, attached to its motor as a controller would be
struct ConstantCommandSpec : SpecOf<ConstantCommandSpec> {
    static constexpr const char* kTypeName = "ConstantCommand";
    std::string motor;
    double torque = 0;
};

class ConstantCommand : public ComponentOf<ConstantCommandSpec>, public MotorCommand {
public:
    using ComponentOf::ComponentOf;
    ComponentKind kind() const override { return ComponentKind::Force; }
    std::vector<std::string> requiredComponents() const override { return {spec().motor}; }
    void addToSystem(SystemBuilder& builder) const override {
        Motor::attachCommand(builder, spec().motor, this);
    }
    double calcCommandedTorque(const SimTK::State&) const override { return spec().torque; }
};

Registry registry() {
    Registry r = test::deviceRegistry();
    auto t = AttributeTable::forRecord<ConstantCommandSpec>();
    t->text("motor", &ConstantCommandSpec::motor);
    t->real("torque", &ConstantCommandSpec::torque);
    r.add<ConstantCommandSpec, ConstantCommand>("test command", t);
    return r;
}

// one gear of inertia 1e-4 kg m^2 about its pin, driven by the motor
std::string gear(const std::string& motor, const std::string& command = "") {
    return test::modelXml(
        "<Body name=\"gear\" mass=\"0.01\" inertia=\"1e-4 1e-4 1e-4 0 0 0\"/>\n"
        "<PinJoint name=\"pin\" parent=\"ground\" child=\"gear\" coordinate=\"motor_angle\"/>\n" +
        command + "\n<Motor name=\"motor\" coordinate=\"motor_angle\" " + motor + "/>");
}

}  // namespace

TEST(Motor, TorqueLawHasEachTermAlone) {
    const auto r = registry();
    Model m(readModelString(gear("damping=\"0.2\" coulomb_friction=\"0.05\" "
                                 "friction_transition_speed=\"0.1\" torque_limit=\"4.1\"",
                                 "<ConstantCommand name=\"c\" motor=\"motor\" torque=\"9\"/>"),
                            r),
            r);
    const auto motor = m.findComponentAs<Motor>("motor")->bind(m);
    SimTK::State s = m.initialState();
    s.updU()[0] = 0.3;
    m.system().realize(s, SimTK::Stage::Velocity);
    const MotorTorques t = motor.calcTorques(s);
    EXPECT_DOUBLE_EQ(t.commanded, 9);
    EXPECT_DOUBLE_EQ(t.applied, 4.1);  // saturated
    EXPECT_DOUBLE_EQ(t.damping, -0.2 * 0.3);
    EXPECT_DOUBLE_EQ(t.friction, -0.05 * std::tanh(0.3 / 0.1));
    EXPECT_DOUBLE_EQ(t.total, t.applied + t.damping + t.friction);
    // the gear's acceleration is the total torque over its inertia
    m.system().realize(s, SimTK::Stage::Acceleration);
    EXPECT_NEAR(s.getUDot()[0], t.total / 1e-4, 1e-9);
}

TEST(Motor, ViscousDecayFollowsItsClosedForm) {
    const auto r = registry();
    Model m(readModelString(gear("damping=\"2e-4\""), r), r);
    SimTK::State s = m.initialState();
    s.updU()[0] = 1.0;
    SimTK::RungeKuttaMersonIntegrator integrator(m.system());
    integrator.setAccuracy(1e-10);
    SimTK::TimeStepper stepper(m.system(), integrator);
    stepper.initialize(s);
    stepper.stepTo(1.0);
    // I w' = -b w: w = w0 exp(-b t / I), angle = (I / b) w0 (1 - exp(-b t / I))
    const double rate = 2e-4 / 1e-4;
    EXPECT_NEAR(integrator.getState().getU()[0], std::exp(-rate), 1e-8);
    EXPECT_NEAR(integrator.getState().getQ()[0], (1 - std::exp(-rate)) / rate, 1e-8);
}

TEST(Motor, DampingIsAStateParameter) {
    const auto r = registry();
    Model m(readModelString(gear("damping=\"0.1\""), r), r);
    const auto motor = m.findComponentAs<Motor>("motor")->bind(m);
    SimTK::State s = m.initialState();
    m.setStateParameter(s, "motor", "damping", {0.5});
    s.updU()[0] = 2;
    m.system().realize(s, SimTK::Stage::Velocity);
    EXPECT_DOUBLE_EQ(motor.calcTorques(s).damping, -1.0);
    EXPECT_DOUBLE_EQ(motor.calcTorques(s).commanded, 0.0);  // nothing attached
}

TEST(Motor, CoordinateMustBeAPin) {
    const auto r = registry();
    const std::string xml = test::modelXml(
        "<Body name=\"gear\" mass=\"0.01\" inertia=\"1e-4 1e-4 1e-4 0 0 0\"/>\n"
        "<PinJoint name=\"pin\" parent=\"ground\" child=\"gear\" coordinate=\"q\"/>\n"
        "<Motor name=\"motor\" coordinate=\"motor_angle\"/>");
    EXPECT_EQ(test::inputErrorOf([&] { Model m(readModelString(xml, r, "m.xml"), r); }),
              "m.xml:4: error: Motor 'motor': coordinate 'motor_angle' is not the coordinate of "
              "a PinJoint");
}

TEST(Motor, StateAttributesActAsARebuiltModelWould) {
    const auto r = registry();
    const ModelSpec spec = readModelString(gear("damping=\"0.2\" coulomb_friction=\"0.05\""), r);
    ModelSpec edited = spec;
    setAttribute(r, *edited.upd("motor"), "damping", "0.7");
    setAttribute(r, *edited.upd("motor"), "coulomb_friction", "0.01");
    Model shared(spec, r), rebuilt(edited, r);
    const Motor& motor = *shared.findComponentAs<Motor>("motor");
    SimTK::State a = shared.initialState(), b = rebuilt.initialState();
    shared.applyStateParameters(*edited.find("motor"), a);
    a.updU()[0] = b.updU()[0] = 0.3;
    shared.system().realize(a, SimTK::Stage::Velocity);
    rebuilt.system().realize(b, SimTK::Stage::Velocity);
    const MotorTorques ta = motor.bind(shared).calcTorques(a);
    const MotorTorques tb = rebuilt.findComponentAs<Motor>("motor")->bind(rebuilt).calcTorques(b);
    EXPECT_DOUBLE_EQ(ta.damping, tb.damping);
    EXPECT_DOUBLE_EQ(ta.friction, tb.friction);
    EXPECT_DOUBLE_EQ(ta.damping, -0.7 * 0.3);
    // a spec of another type under the motor's name is refused
    auto wrong = edited.find("gear")->clone();
    wrong->name = "motor";
    EXPECT_THROW(shared.applyStateParameters(*wrong, a), std::invalid_argument);
    EXPECT_EQ(shared.getStateParameter(a, "motor", "damping"), std::vector<double>{0.7});
    EXPECT_THROW(shared.getStateParameter(a, "motor", "torque_limit"), std::out_of_range);
}
