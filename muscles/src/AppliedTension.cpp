#include "handexo/muscles/AppliedTension.h"

#include "PathTensionForce.h"

namespace handexo {

void AppliedTension::set(SimTK::State& state, double tension) const {
    if (!m_force) throw std::logic_error("AppliedTension::set on an unbound handle");
    m_force->setTension(state, tension);
}

double AppliedTension::get(const SimTK::State& state) const {
    if (!m_force) throw std::logic_error("AppliedTension::get on an unbound handle");
    return m_force->getTension(state);
}

}  // namespace handexo
