#include "handexo/core/SystemBuilder.h"

#include <stdexcept>

#include "handexo/core/Body.h"

namespace handexo {

SystemBuilder::SystemBuilder() : m_matter(m_system), m_forces(m_system) {
    m_bodies[Body::kGround] = SimTK::GroundIndex;
}

void SystemBuilder::addBody(const std::string& name, SimTK::MobilizedBodyIndex index) {
    if (!m_bodies.emplace(name, index).second)
        throw std::logic_error("body '" + name + "' added to the system twice");
}

bool SystemBuilder::hasBody(const std::string& name) const {
    return m_bodies.count(name) > 0;
}

SimTK::MobilizedBodyIndex SystemBuilder::bodyIndex(const std::string& name) const {
    const auto it = m_bodies.find(name);
    if (it == m_bodies.end()) throw std::out_of_range("no body '" + name + "' in the system");
    return it->second;
}

const SimTK::MobilizedBody& SystemBuilder::body(const std::string& name) const {
    return m_matter.getMobilizedBody(bodyIndex(name));
}

SimTK::MobilizedBody& SystemBuilder::updBody(const std::string& name) {
    return m_matter.updMobilizedBody(bodyIndex(name));
}

void SystemBuilder::addCoordinate(CoordinateInfo info) {
    if (hasCoordinate(info.name))
        throw std::logic_error("coordinate '" + info.name + "' added twice");
    m_coordinates.push_back(std::move(info));
}

bool SystemBuilder::hasCoordinate(const std::string& name) const {
    for (const auto& c : m_coordinates)
        if (c.name == name) return true;
    return false;
}

const CoordinateInfo& SystemBuilder::coordinate(const std::string& name) const {
    for (const auto& c : m_coordinates)
        if (c.name == name) return c;
    throw std::out_of_range("no coordinate '" + name + "' in the system");
}

SimTK::QIndex SystemBuilder::qIndex(const SimTK::State& state, const std::string& name) const {
    const CoordinateInfo& c = coordinate(name);
    return SimTK::QIndex(m_matter.getMobilizedBody(c.body).getFirstQIndex(state) + c.qInMobilizer);
}

SimTK::UIndex SystemBuilder::uIndex(const SimTK::State& state, const std::string& name) const {
    const CoordinateInfo& c = coordinate(name);
    return SimTK::UIndex(m_matter.getMobilizedBody(c.body).getFirstUIndex(state) + c.qInMobilizer);
}

void SystemBuilder::addStation(StationInfo info) {
    m_stations.push_back(std::move(info));
}

const StationInfo& SystemBuilder::station(const std::string& name) const {
    for (const auto& s : m_stations)
        if (s.name == name) return s;
    throw std::out_of_range("no station '" + name + "' in the system");
}

void SystemBuilder::addForce(const std::string& owner, SimTK::ForceIndex index,
                             SimTK::Force::Custom::Implementation* implementation) {
    m_forceIndices[owner] = index;
    if (implementation) m_customForces[owner] = implementation;
}

SimTK::Force::Custom::Implementation* SystemBuilder::customForce(const std::string& owner) const {
    const auto it = m_customForces.find(owner);
    return it == m_customForces.end() ? nullptr : it->second;
}

void SystemBuilder::addConstraint(const std::string& owner, SimTK::ConstraintIndex index) {
    m_constraints[owner].push_back(index);
}

SimTK::ForceIndex SystemBuilder::forceIndex(const std::string& owner) const {
    const auto it = m_forceIndices.find(owner);
    if (it == m_forceIndices.end()) throw std::out_of_range("no force owned by '" + owner + "'");
    return it->second;
}

std::vector<SimTK::ConstraintIndex> SystemBuilder::constraintsOf(const std::string& owner) const {
    const auto it = m_constraints.find(owner);
    return it == m_constraints.end() ? std::vector<SimTK::ConstraintIndex>{} : it->second;
}

SimTK::Rotation bodyFixedXYZ(const std::array<double, 3>& a) {
    return SimTK::Rotation(SimTK::BodyRotationSequence, a[0], SimTK::XAxis, a[1], SimTK::YAxis,
                           a[2], SimTK::ZAxis);
}

}  // namespace handexo
