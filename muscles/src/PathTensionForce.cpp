#include "PathTensionForce.h"

#include "PathForces.h"

namespace handexo::detail {

double PathTensionImpl::Ramp::at(double t) const {
    if (t >= start + duration) return to;
    if (t <= start) return from;
    return from + (to - from) * (t - start) / duration;
}

void PathTensionImpl::realizeTopology(SimTK::State& state) const {
    m_tensionIndex = allocateDiscrete(m_forces, state, SimTK::Stage::Dynamics, Ramp{});
}

const PathTensionImpl::Ramp& PathTensionImpl::getRamp(const SimTK::State& state) const {
    return getDiscrete<Ramp>(m_forces, state, m_tensionIndex);
}

double PathTensionImpl::getTension(const SimTK::State& state) const {
    return getRamp(state).at(state.getTime());
}

void PathTensionImpl::setTension(SimTK::State& state, double tension) const {
    setRamp(state, Ramp{tension, tension, 0, 0});
}

void PathTensionImpl::setRamp(SimTK::State& state, const Ramp& ramp) const {
    updDiscrete<Ramp>(m_forces, state, m_tensionIndex) = ramp;
}

void PathTensionImpl::calcForce(const SimTK::State& state,
                                SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                                SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector& mobilityForces) const {
    const double tension = getTension(state);
    if (tension == 0) return;
    const BoundPath& path = m_path.getBound();
    PathForceAccumulator forces(path, state, tension, bodyForces, mobilityForces);
    forEachStation(path, state, false,
                   [&](const Station& s, const Station* previous) { forces.add(s, previous); });
}

}  // namespace handexo::detail
