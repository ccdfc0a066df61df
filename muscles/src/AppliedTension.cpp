#include "handexo/muscles/AppliedTension.h"

#include "PathTensionForce.h"

namespace handexo {

void AppliedTension::set(SimTK::State& state, double tension) const {
    if (!m_force) throw std::logic_error("AppliedTension::set on an unbound handle");
    m_force->setTension(state, tension);
}

void AppliedTension::rampTo(SimTK::State& state, double tension, double duration) const {
    if (!m_force) throw std::logic_error("AppliedTension::rampTo on an unbound handle");
    if (!(duration > 0))
        throw std::invalid_argument("AppliedTension::rampTo: duration must be > 0");
    const double t = state.getTime();
    m_force->setRamp(state, {m_force->getTension(state), tension, t, duration});
}

double AppliedTension::get(const SimTK::State& state) const {
    if (!m_force) throw std::logic_error("AppliedTension::get on an unbound handle");
    return m_force->getTension(state);
}

}  // namespace handexo
