#include "handexo/controllers/Controller.h"

#include <nlohmann/json.hpp>

#include "ControllerImpl.h"
#include "handexo/core/Model.h"
#include "handexo/core/PinJoint.h"
#include "handexo/devices/Motor.h"

namespace handexo {

void Controller::validate(Diagnostics& diagnostics) const {
    if (fields().gear_ratio == 0) error(diagnostics, "gear_ratio must be non-zero");
    if (fields().delay > 0 && fields().sample_rate == 0)
        error(diagnostics, "a sensor delay needs a sampled loop (sample_rate > 0)");
    // the delay line holds delay * sample_rate readings in the State
    if (fields().delay * fields().sample_rate > kMaxDelaySamples)
        error(diagnostics,
              "delay * sample_rate = " + std::to_string(fields().delay * fields().sample_rate) +
                  " readings: at most " + std::to_string(kMaxDelaySamples) +
                  " (the delay line is part of every State)");
}

void Controller::connect(ConnectContext& context) {
    m_motor = context.require<Motor>(*this, "motor", fields().motor, "Motor");
    m_cell = context.require<LoadCell>(*this, "load_cell", fields().load_cell, "LoadCell");
    const Component* joint = context.findJointOfCoordinate(fields().ring_gear);
    m_ringJoint = dynamic_cast<const PinJoint*>(joint) ? joint->name() : "";
    if (m_ringJoint.empty())
        error(context.diagnostics(),
              "ring_gear '" + fields().ring_gear + "' is not the coordinate of a PinJoint");
}

std::vector<std::string> Controller::requiredComponents() const {
    return {fields().motor, fields().load_cell, m_ringJoint};
}

namespace {
const ControllerImpl& implOf(const SystemBuilder& built, const std::string& name) {
    return dynamic_cast<const ControllerImpl&>(*built.customForce(name));
}
}  // namespace

void Controller::addToSystem(SystemBuilder& builder) const {
    auto* impl =
        new ControllerImpl(builder.forces(), *this, m_cell->bind(builder),
                           builder.independentCoordinate(m_motor->spec().coordinate, name()));
    SimTK::Force::Custom force(builder.forces(), impl);  // Simbody owns impl
    builder.addForce(name(), force.getForceIndex(), impl);
    Motor::attachCommand(builder, fields().motor, impl);
    if (isSampled())
        builder.system().addEventHandler(new ControllerSampler(*impl, fields().sample_rate));
}

void Controller::initState(const Model& model, SimTK::State& state) const {
    const SystemBuilder& built = model.built();
    model.system().realize(state, SimTK::Stage::Position);
    // the ring centre's circle about the ring gear's axis, in ground
    const CoordinateInfo& gear = built.coordinate(fields().ring_gear);
    SimTK::Transform X_GF;  // the gear's axis frame: it turns about its z
    if (gear.isFollower()) {
        X_GF = built.frame(gear.followerBody).calcAxisFrame(built.matter(), state);
    } else {
        const SimTK::MobilizedBody& part = built.matter().getMobilizedBody(gear.body);
        X_GF = part.getParentMobilizedBody().getBodyTransform(state) * part.getInboardFrame(state);
    }
    RingKinematics k;
    k.axis = fromSimTK(X_GF.z());  // Simbody pins turn about z of their inboard frame
    k.centre = fromSimTK(X_GF.p());
    k.ratio = fields().gear_ratio;
    // the ring centre now, turned back to zero motor angle
    k.ring = m_cell->bind(built).ringCentreInGround(state);
    k.ring = k.ringAt(-built.getCoordinateValue(state, m_motor->spec().coordinate));
    implOf(built, name()).initialize(state, k);
}

void Controller::setParameters(const Model& model, SimTK::State& state,
                               const std::vector<double>& values) const {
    const auto names = law().parameterNames();
    if (values.size() != names.size())
        throw std::invalid_argument(typeName() + " '" + name() +
                                    "': " + std::to_string(names.size()) + " parameters, given " +
                                    std::to_string(values.size()));
    const Handle handle = bind(model);
    for (std::size_t i = 0; i < names.size(); ++i) handle.setParameter(state, names[i], values[i]);
}

Controller::Handle Controller::bind(const Model& model) const {
    return Handle(&implOf(model.built(), name()));
}

ControllerReport Controller::Handle::calcReport(const SimTK::State& state) const {
    return m_impl->calcReport(state);
}

namespace {
int parameterIndex(const Controller& c, const std::string& name) {
    const auto names = c.law().parameterNames();
    for (std::size_t i = 0; i < names.size(); ++i)
        if (names[i] == name) return int(i);
    std::string known;
    for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
    throw InputError(
        c.location(), c.typeName(), c.name(),
        "has no parameter '" + name + "' (parameters: " + (known.empty() ? "none" : known) + ")");
}
}  // namespace

void Controller::Handle::setParameter(SimTK::State& state, const std::string& name,
                                      double value) const {
    m_impl->updParameters(state)[parameterIndex(m_impl->controller(), name)] = value;
}

double Controller::Handle::getParameter(const SimTK::State& state, const std::string& name) const {
    return m_impl->getParameters(state)[parameterIndex(m_impl->controller(), name)];
}

void Controller::describe(const Model& model, const SimTK::State& state,
                          nlohmann::json& out) const {
    const ControllerReport r = bind(model).calcReport(state);
    out["motor"] = fields().motor;
    out["sample_rate"] = fields().sample_rate;
    out["torque"] = r.torque;
    out["desired_angle"] = r.desiredAngle;
    const auto names = law().parameterNames();
    const auto values = parameters();
    for (std::size_t i = 0; i < names.size(); ++i) out["parameters"][names[i]] = values[i];
}

}  // namespace handexo
