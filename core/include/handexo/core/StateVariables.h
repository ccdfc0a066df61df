#pragma once
/// \file
/// Typed access to the discrete variables components keep in the State (parameters a sweep varies
/// without rebuilding, sampled controller values). Includes Simbody: for .cpp files only.

#include <Simbody.h>

namespace handexo {

template <class T>
const T& getDiscrete(const SimTK::Subsystem& owner, const SimTK::State& state,
                     SimTK::DiscreteVariableIndex index) {
    return SimTK::Value<T>::downcast(owner.getDiscreteVariable(state, index));
}

template <class T>
T& updDiscrete(const SimTK::Subsystem& owner, SimTK::State& state,
               SimTK::DiscreteVariableIndex index) {
    return SimTK::Value<T>::updDowncast(owner.updDiscreteVariable(state, index));
}

template <class T>
SimTK::DiscreteVariableIndex allocateDiscrete(const SimTK::Subsystem& owner, SimTK::State& state,
                                              SimTK::Stage invalidates, const T& initial) {
    return owner.allocateDiscreteVariable(state, invalidates, new SimTK::Value<T>(initial));
}

inline SimTK::Vec3 toSimTK(const std::array<double, 3>& v) {
    return {v[0], v[1], v[2]};
}
inline std::array<double, 3> fromSimTK(const SimTK::Vec3& v) {
    return {v[0], v[1], v[2]};
}

}  // namespace handexo
