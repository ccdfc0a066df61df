#pragma once
/// \file
/// The State-held value of one attribute marked `inState()` (Attribute.h): a discrete variable of
/// the force subsystem (Instance stage), allocated for every such attribute of every component by
/// the model (SystemBuilder::addStateParameter), initialised from the spec, read by the component
/// through this handle. Includes Simbody: for .cpp files only.

#include <Simbody.h>

#include <string>
#include <vector>

namespace handexo {

class StateParameter {
public:
    StateParameter() = default;

    /// Numbers in the value (1 for a real or an angle, 3 for a vector, ...).
    int width() const { return m_width; }
    /// A one-number value (width 1).
    double getReal(const SimTK::State& state) const {
        return SimTK::Value<double>::downcast(m_owner->getDiscreteVariable(state, *m_index));
    }
    /// A three-number value (width 3).
    const SimTK::Vec3& getVec3(const SimTK::State& state) const {
        return SimTK::Value<SimTK::Vec3>::downcast(m_owner->getDiscreteVariable(state, *m_index));
    }
    std::vector<double> getNumbers(const SimTK::State& state) const;
    /// Sets the value (width numbers; invalidates Instance stage).
    void setNumbers(SimTK::State& state, const std::vector<double>& numbers) const;

private:
    friend class ParameterStore;
    StateParameter(const SimTK::Subsystem& owner, const SimTK::DiscreteVariableIndex& index,
                   int width)
        : m_owner(&owner), m_index(&index), m_width(width) {}
    const SimTK::Subsystem* m_owner = nullptr;
    const SimTK::DiscreteVariableIndex* m_index = nullptr;  // filled at realizeTopology
    int m_width = 0;
};

}  // namespace handexo
