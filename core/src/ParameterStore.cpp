#include "ParameterStore.h"

#include <stdexcept>

namespace handexo {

std::vector<double> StateParameter::getNumbers(const SimTK::State& state) const {
    if (m_width == 1) return {getReal(state)};
    if (m_width == 3) {
        const SimTK::Vec3& v = getVec3(state);
        return {v[0], v[1], v[2]};
    }
    const SimTK::Vector& v =
        SimTK::Value<SimTK::Vector>::downcast(m_owner->getDiscreteVariable(state, *m_index));
    return std::vector<double>(&v[0], &v[0] + v.size());
}

void StateParameter::setNumbers(SimTK::State& state, const std::vector<double>& x) const {
    if (int(x.size()) != m_width)
        throw std::invalid_argument("state parameter: " + std::to_string(m_width) +
                                    " numbers expected, got " + std::to_string(x.size()));
    SimTK::AbstractValue& value = m_owner->updDiscreteVariable(state, *m_index);
    if (m_width == 1) {
        SimTK::Value<double>::updDowncast(value) = x[0];
    } else if (m_width == 3) {
        SimTK::Value<SimTK::Vec3>::updDowncast(value) = SimTK::Vec3(x[0], x[1], x[2]);
    } else {
        SimTK::Vector& v = SimTK::Value<SimTK::Vector>::updDowncast(value);
        for (int i = 0; i < m_width; ++i) v[i] = x[i];
    }
}

void ParameterStore::add(const std::string& owner, const std::string& attribute,
                         std::vector<double> initial) {
    if (has(owner, attribute))
        throw std::logic_error("state parameter " + owner + "." + attribute + " added twice");
    m_entries.push_back({owner, attribute, std::move(initial), {}});
}

const ParameterStore::Entry* ParameterStore::findEntry(const std::string& owner,
                                                       const std::string& attribute) const {
    for (const Entry& e : m_entries)
        if (e.owner == owner && e.attribute == attribute) return &e;
    return nullptr;
}

bool ParameterStore::has(const std::string& owner, const std::string& attribute) const {
    return findEntry(owner, attribute) != nullptr;
}

StateParameter ParameterStore::find(const std::string& owner, const std::string& attribute) const {
    const Entry* e = findEntry(owner, attribute);
    if (!e)
        throw std::logic_error("'" + owner + "' has no state parameter '" + attribute +
                               "' (is the attribute marked inState() in its table?)");
    return StateParameter(m_forces, e->index, int(e->initial.size()));
}

void ParameterStore::realizeTopology(SimTK::State& state) const {
    for (const Entry& e : m_entries) {
        SimTK::AbstractValue* value = nullptr;
        const auto& x = e.initial;
        if (x.size() == 1) {
            value = new SimTK::Value<double>(x[0]);
        } else if (x.size() == 3) {
            value = new SimTK::Value<SimTK::Vec3>(SimTK::Vec3(x[0], x[1], x[2]));
        } else {
            SimTK::Vector v(int(x.size()));
            for (int i = 0; i < v.size(); ++i) v[i] = x[i];
            value = new SimTK::Value<SimTK::Vector>(v);
        }
        e.index = m_forces.allocateDiscreteVariable(state, SimTK::Stage::Instance, value);
    }
}

}  // namespace handexo
