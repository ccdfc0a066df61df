#include "ControllerImpl.h"

#include <cmath>

namespace handexo {

using SimTK::Stage;
using SimTK::State;
using SimTK::Vector;

namespace {
// RingKinematics <-> 10 numbers kept in the State
Vector pack(const RingKinematics& k) {
    Vector v(10);
    for (int i = 0; i < 3; ++i) {
        v[i] = k.axis[i];
        v[3 + i] = k.centre[i];
        v[6 + i] = k.ring[i];
    }
    v[9] = k.ratio;
    return v;
}
RingKinematics unpack(const Vector& v) {
    RingKinematics k;
    for (int i = 0; i < 3; ++i) {
        k.axis[i] = v[i];
        k.centre[i] = v[3 + i];
        k.ring[i] = v[6 + i];
    }
    k.ratio = v[9];
    return k;
}
// the first element, or nullptr for an empty vector (a law without states)
const double* dataOf(const Vector& v) {
    return v.size() ? &v[0] : nullptr;
}
}  // namespace

ControllerImpl::ControllerImpl(const SimTK::GeneralForceSubsystem& forces,
                               const Controller& controller, LoadCell::Handle cell,
                               const CoordinateInfo& motor, std::vector<StateParameter> parameters)
    : m_forces(forces),
      m_controller(controller),
      m_cell(cell),
      m_matter(forces.getMultibodySystem().getMatterSubsystem()),
      m_motorBody(motor.body),
      m_motorQ(motor.qInMobilizer),
      m_parameters(std::move(parameters)),
      m_stateCount(int(controller.law().states().size())) {
    if (m_parameters.size() > std::size_t(ControlLaw::kMaxParameters))
        throw std::logic_error(controller.typeName() + ": a law may have at most " +
                               std::to_string(ControlLaw::kMaxParameters) + " parameters");
}

ControllerImpl::Parameters ControllerImpl::getParameters(const State& state) const {
    Parameters p{};
    for (std::size_t i = 0; i < m_parameters.size(); ++i) p[i] = m_parameters[i].getReal(state);
    return p;
}

int ControllerImpl::delaySamples() const {
    const ControllerFields& f = m_controller.fields();
    return f.sample_rate > 0 ? int(std::lround(f.delay * f.sample_rate)) : 0;
}

void ControllerImpl::realizeTopology(State& state) const {
    m_kinematicsIndex = allocateDiscrete(m_forces, state, Stage::Instance, pack({}));
    const int n = m_stateCount;
    if (m_controller.isSampled()) {
        m_sampledStateIndex = allocateDiscrete(m_forces, state, Stage::Dynamics, Vector(n, 0.0));
        m_heldIndex = allocateDiscrete(m_forces, state, Stage::Dynamics, SimTK::Vec2(0));
        m_bufferIndex = allocateDiscrete(m_forces, state, Stage::Dynamics,
                                         Vector(3 * (delaySamples() + 1), 0.0));
    } else if (n > 0) {
        m_zIndex = m_forces.allocateZ(state, Vector(n, 0.0));
    }
}

const double* ControllerImpl::states(const State& state) const {
    if (m_stateCount == 0) return nullptr;
    if (m_controller.isSampled())
        return dataOf(getDiscrete<Vector>(m_forces, state, m_sampledStateIndex));
    return &m_forces.getZ(state)[m_zIndex];
}

ControlInputs ControllerImpl::calcInputs(const State& state,
                                         const SimTK::Vec3& forceInSensor) const {
    const SimTK::MobilizedBody& gear = m_matter.getMobilizedBody(m_motorBody);
    ControlInputs in;
    in.time = state.getTime();
    in.motorAngle = gear.getOneQ(state, m_motorQ);
    in.motorSpeed = gear.getOneU(state, m_motorQ);
    in.force = m_cell.sensorToGround(state, fromSimTK(forceInSensor));
    double* value = in.outputs.data();
    for (const BoundOutput& o : m_outputs) {
        o.calc(state, value);
        value += o.width();
    }
    return in;
}

double ControllerImpl::calcCommandedTorque(const State& state) const {
    if (m_controller.isSampled()) return getDiscrete<SimTK::Vec2>(m_forces, state, m_heldIndex)[0];
    return calcContinuousOutputs(state).torque;
}

ControlOutputs ControllerImpl::calcContinuousOutputs(const State& state) const {
    const ControlLaw& law = m_controller.law();
    // a law that ignores the ring force does not read the load cell
    const SimTK::Vec3 reading =
        law.readsForce() ? toSimTK(m_cell.calcReadingWithoutNoise(state)) : SimTK::Vec3(0);
    const ControlInputs in = calcInputs(state, reading);
    const RingKinematics kin = unpack(getDiscrete<Vector>(m_forces, state, m_kinematicsIndex));
    return law.calcOutputs(in, kin, getParameters(state).data(), states(state));
}

void ControllerImpl::realizeAcceleration(const State& state) const {
    const ControlLaw& law = m_controller.law();
    if (m_controller.isSampled() || m_stateCount == 0) return;
    // continuous mode: the law's states are integrated with the system (the reading has its
    // bias but no noise: noise is defined per sample)
    const ControlInputs in = calcInputs(state, toSimTK(m_cell.calcReadingWithoutNoise(state)));
    const RingKinematics kin = unpack(getDiscrete<Vector>(m_forces, state, m_kinematicsIndex));
    Vector& zDot = m_forces.updZDot(state);
    law.calcStateDerivatives(in, kin, getParameters(state).data(), states(state), &zDot[m_zIndex]);
}

void ControllerImpl::initialize(State& state, const RingKinematics& kinematics) const {
    updDiscrete<Vector>(m_forces, state, m_kinematicsIndex) = pack(kinematics);
    // (changing an Instance-stage value took the state back to Model stage)
    m_forces.getMultibodySystem().realize(state, Stage::Velocity);
    const ControlLaw& law = m_controller.law();
    const SimTK::Vec3 reading = toSimTK(m_cell.calcReading(state, 0));
    const ControlInputs in = calcInputs(state, reading);
    const std::vector<double> x = law.initialStates(kinematics, in, getParameters(state).data());
    if (m_controller.isSampled()) {
        Vector& s = updDiscrete<Vector>(m_forces, state, m_sampledStateIndex);
        for (int i = 0; i < s.size(); ++i) s[i] = x[i];
        Vector& buffer = updDiscrete<Vector>(m_forces, state, m_bufferIndex);
        for (int i = 0; i < buffer.size(); ++i) buffer[i] = reading[i % 3];
        const ControlOutputs out =
            law.calcOutputs(in, kinematics, getParameters(state).data(), dataOf(s));
        updDiscrete<SimTK::Vec2>(m_forces, state, m_heldIndex) =
            SimTK::Vec2(out.torque, out.desiredAngle);
    } else if (!x.empty()) {
        for (std::size_t i = 0; i < x.size(); ++i) m_forces.updZ(state)[m_zIndex + int(i)] = x[i];
    }
}

void ControllerImpl::sample(State& state) const {
    const ControlLaw& law = m_controller.law();
    const double period = 1.0 / m_controller.fields().sample_rate;
    const long k = std::lround(state.getTime() / period);
    // the newest reading enters the delay line; the oldest is used
    Vector& buffer = updDiscrete<Vector>(m_forces, state, m_bufferIndex);
    for (int i = 0; i + 3 < buffer.size(); ++i) buffer[i] = buffer[i + 3];
    const Vec3 reading = m_cell.calcReading(state, k);
    for (int i = 0; i < 3; ++i) buffer[buffer.size() - 3 + i] = reading[i];
    const ControlInputs in = calcInputs(state, SimTK::Vec3(buffer[0], buffer[1], buffer[2]));
    const RingKinematics kin = unpack(getDiscrete<Vector>(m_forces, state, m_kinematicsIndex));
    const Parameters p = getParameters(state);
    Vector& x = updDiscrete<Vector>(m_forces, state, m_sampledStateIndex);
    if (x.size() > 0) law.step(in, kin, p.data(), period, &x[0]);
    const ControlOutputs out = law.calcOutputs(in, kin, p.data(), dataOf(x));
    updDiscrete<SimTK::Vec2>(m_forces, state, m_heldIndex) =
        SimTK::Vec2(out.torque, out.desiredAngle);
}

ControllerReport ControllerImpl::calcReport(const State& state) const {
    const double* x = states(state);
    ControllerReport report;
    report.states.assign(x, x + m_stateCount);
    if (m_controller.isSampled()) {
        const SimTK::Vec2& held = getDiscrete<SimTK::Vec2>(m_forces, state, m_heldIndex);
        report.torque = held[0];
        report.desiredAngle = held[1];
        return report;
    }
    const ControlOutputs out = calcContinuousOutputs(state);
    report.torque = out.torque;
    report.desiredAngle = out.desiredAngle;
    return report;
}

SimTK::Real ControllerSampler::getNextEventTime(const SimTK::State& state,
                                                bool includeCurrentTime) const {
    const double t = state.getTime();
    auto sampleTime = [this](long k) { return double(k) / m_rate; };
    long k = std::max(0L, long(std::floor(t * m_rate)) - 1);
    while (sampleTime(k) < t || (sampleTime(k) == t && !includeCurrentTime)) ++k;
    return sampleTime(k);
}

}  // namespace handexo
