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
// the sampled loop's held command and the force its law acted on
using Held = SimTK::Vec<5>;
Held held(const ControlOutputs& out, const ControlInputs& in) {
    return Held(out.torque, out.desiredAngle, in.force[0], in.force[1], in.force[2]);
}
SimTK::Vec3 zVec3(const SimTK::Vector& z, SimTK::ZIndex i) {
    return SimTK::Vec3(z[i], z[i + 1], z[i + 2]);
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
      m_stateCount(int(controller.law().states().size())),
      m_filtered(controller.law().readsForce() && controller.fields().force_cutoff > 0) {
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
        m_heldIndex = allocateDiscrete(m_forces, state, Stage::Dynamics, Held(0));
        m_bufferIndex = allocateDiscrete(m_forces, state, Stage::Dynamics,
                                         Vector(3 * (delaySamples() + 1), 0.0));
        if (m_filtered)
            m_filteredIndex = allocateDiscrete(m_forces, state, Stage::Dynamics, SimTK::Vec3(0));
    } else {
        if (n > 0) m_zIndex = m_forces.allocateZ(state, Vector(n, 0.0));
        if (m_filtered) m_filterZIndex = m_forces.allocateZ(state, Vector(3, 0.0));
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
    if (m_controller.isSampled()) return getDiscrete<Held>(m_forces, state, m_heldIndex)[0];
    return calcContinuousOutputs(state).torque;
}

ControlInputs ControllerImpl::calcContinuousInputs(const State& state) const {
    // a law that ignores the ring force does not read the load cell; a filtered one reads its
    // filter's state (the reading has its bias but no noise: noise is defined per sample)
    if (m_filtered) return calcInputs(state, zVec3(m_forces.getZ(state), m_filterZIndex));
    const SimTK::Vec3 reading = m_controller.law().readsForce()
                                    ? toSimTK(m_cell.calcReadingWithoutNoise(state))
                                    : SimTK::Vec3(0);
    return calcInputs(state, reading);
}

ControlOutputs ControllerImpl::calcContinuousOutputs(const State& state) const {
    const ControlLaw& law = m_controller.law();
    const ControlInputs in = calcContinuousInputs(state);
    const RingKinematics kin = unpack(getDiscrete<Vector>(m_forces, state, m_kinematicsIndex));
    return law.calcOutputs(in, kin, getParameters(state).data(), states(state));
}

void ControllerImpl::realizeAcceleration(const State& state) const {
    const ControlLaw& law = m_controller.law();
    if (m_controller.isSampled() || (m_stateCount == 0 && !m_filtered)) return;
    // continuous mode: the law's states (and the filter's) are integrated with the system (the
    // reading has its bias but no noise: noise is defined per sample)
    Vector& zDot = m_forces.updZDot(state);
    if (m_filtered) {
        const SimTK::Vec3 reading = toSimTK(m_cell.calcReadingWithoutNoise(state));
        const SimTK::Vec3 filtered = zVec3(m_forces.getZ(state), m_filterZIndex);
        const double rate = 2 * M_PI * m_controller.fields().force_cutoff;
        for (int i = 0; i < 3; ++i) zDot[m_filterZIndex + i] = rate * (reading[i] - filtered[i]);
    }
    if (m_stateCount == 0) return;
    const ControlInputs in = calcContinuousInputs(state);
    const RingKinematics kin = unpack(getDiscrete<Vector>(m_forces, state, m_kinematicsIndex));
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
        // the filter starts at the reading: the law's first input is the reading either way
        if (m_filtered) updDiscrete<SimTK::Vec3>(m_forces, state, m_filteredIndex) = reading;
        const ControlOutputs out =
            law.calcOutputs(in, kinematics, getParameters(state).data(), dataOf(s));
        updDiscrete<Held>(m_forces, state, m_heldIndex) = held(out, in);
    } else {
        for (std::size_t i = 0; i < x.size(); ++i) m_forces.updZ(state)[m_zIndex + int(i)] = x[i];
        // the continuous loop reads without noise: its filter starts at that reading
        if (m_filtered) {
            const Vec3 start = m_cell.calcReadingWithoutNoise(state);
            for (int i = 0; i < 3; ++i) m_forces.updZ(state)[m_filterZIndex + i] = start[i];
        }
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
    SimTK::Vec3 used(buffer[0], buffer[1], buffer[2]);
    if (m_filtered) {
        // F_f += alpha (F - F_f), alpha = 1 - exp(-2 pi fc / rate), as alpha F + (1 - alpha) F_f;
        // a cut-off far above the rate (exp rounds to 0, alpha to 1) is the reading bit for bit
        const double keep = std::exp(-2 * M_PI * m_controller.fields().force_cutoff /
                                     m_controller.fields().sample_rate);
        SimTK::Vec3& filtered = updDiscrete<SimTK::Vec3>(m_forces, state, m_filteredIndex);
        filtered = keep == 0 ? used : (1 - keep) * used + keep * filtered;
        used = filtered;
    }
    const ControlInputs in = calcInputs(state, used);
    const RingKinematics kin = unpack(getDiscrete<Vector>(m_forces, state, m_kinematicsIndex));
    const Parameters p = getParameters(state);
    Vector& x = updDiscrete<Vector>(m_forces, state, m_sampledStateIndex);
    if (x.size() > 0) law.step(in, kin, p.data(), period, &x[0]);
    const ControlOutputs out = law.calcOutputs(in, kin, p.data(), dataOf(x));
    updDiscrete<Held>(m_forces, state, m_heldIndex) = held(out, in);
}

ControllerReport ControllerImpl::calcReport(const State& state) const {
    const double* x = states(state);
    ControllerReport report;
    report.states.assign(x, x + m_stateCount);
    if (m_controller.isSampled()) {
        const Held& h = getDiscrete<Held>(m_forces, state, m_heldIndex);
        report.torque = h[0];
        report.desiredAngle = h[1];
        report.force = {h[2], h[3], h[4]};
        return report;
    }
    const ControlInputs in = calcContinuousInputs(state);
    const RingKinematics kin = unpack(getDiscrete<Vector>(m_forces, state, m_kinematicsIndex));
    const ControlOutputs out =
        m_controller.law().calcOutputs(in, kin, getParameters(state).data(), x);
    report.torque = out.torque;
    report.desiredAngle = out.desiredAngle;
    report.force = in.force;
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
