#include "handexo/core/SystemBuilder.h"

#include <stdexcept>

#include "ParameterStore.h"
#include "handexo/core/Body.h"

namespace handexo {

SystemBuilder::SystemBuilder()
    : m_matter(m_system),
      m_forces(m_system),
      m_parameters(std::make_unique<ParameterStore>(m_forces)),
      m_parameterView(m_parameters.get()) {
    m_bodies[Body::kGround] = SimTK::GroundIndex;
    m_frames.emplace(Body::kGround, BodyFrame::mobilized(SimTK::GroundIndex));
}

SystemBuilder::~SystemBuilder() = default;

void SystemBuilder::addStateParameter(const std::string& owner, const std::string& attribute,
                                      std::vector<double> initial) {
    if (!m_parameters) throw std::logic_error("addStateParameter after SystemBuilder::finish");
    m_parameters->add(owner, attribute, std::move(initial));
}

StateParameter SystemBuilder::stateParameter(const std::string& owner,
                                             const std::string& attribute) const {
    return m_parameterView->find(owner, attribute);
}

void SystemBuilder::finish() {
    if (!m_parameters) throw std::logic_error("SystemBuilder::finish called twice");
    // last of the force elements, so that adding it moves no other element's index
    SimTK::Force::Custom(m_forces, m_parameters.release());  // Simbody owns it now
}

void SystemBuilder::addBody(const std::string& name, SimTK::MobilizedBodyIndex index) {
    if (!m_frames.emplace(name, BodyFrame::mobilized(index)).second)
        throw std::logic_error("body '" + name + "' added to the system twice");
    m_bodies.emplace(name, index);
}

void SystemBuilder::addFollowerBody(const std::string& name, const BodyFrame& frame) {
    if (!frame.isFollower())
        throw std::logic_error("addFollowerBody: '" + name + "' is no follower");
    if (!m_frames.emplace(name, frame).second)
        throw std::logic_error("body '" + name + "' added to the system twice");
}

bool SystemBuilder::hasBody(const std::string& name) const {
    return m_frames.count(name) > 0;
}

SimTK::MobilizedBodyIndex SystemBuilder::bodyIndex(const std::string& name) const {
    const auto it = m_bodies.find(name);
    if (it != m_bodies.end()) return it->second;
    if (m_frames.count(name)) {
        std::string train;
        for (const auto& c : m_coordinates)
            if (c.followerBody == name) train = gearOwner(c.name);
        throw std::logic_error(
            "body '" + name + "' follows its gear train '" + train +
            "' (form=\"reduced\") and is no Simbody body: only ring bushings, markers "
            "and controllers can use it (use form=\"linear\" otherwise)");
    }
    throw std::out_of_range("no body '" + name + "' in the system");
}

const BodyFrame& SystemBuilder::frame(const std::string& name) const {
    const auto it = m_frames.find(name);
    if (it == m_frames.end()) throw std::out_of_range("no body '" + name + "' in the system");
    return it->second;
}

void SystemBuilder::declareGeared(const std::string& coordinate, const std::string& owner) {
    const auto [it, fresh] = m_gearOwners.emplace(coordinate, owner);
    if (!fresh && it->second != owner)
        throw std::logic_error("coordinate '" + coordinate + "' is driven by gear trains '" +
                               it->second + "' and '" + owner + "'");
}

std::string SystemBuilder::gearOwner(const std::string& coordinate) const {
    const auto it = m_gearOwners.find(coordinate);
    return it == m_gearOwners.end() ? "" : it->second;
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

const CoordinateInfo& SystemBuilder::independentCoordinate(const std::string& name,
                                                           const std::string& user) const {
    const CoordinateInfo& c = coordinate(name);
    if (c.isFollower())
        throw std::logic_error("'" + user + "' acts on coordinate '" + name + "', which follows '" +
                               c.follows + "' through gear train '" + gearOwner(name) +
                               "' (form=\"reduced\") and has no mobility of its own; act on '" +
                               c.follows + "' or use form=\"linear\"");
    return c;
}

SimTK::QIndex SystemBuilder::qIndex(const SimTK::State& state, const std::string& name) const {
    const CoordinateInfo& c = independentCoordinate(name, "qIndex");
    return SimTK::QIndex(m_matter.getMobilizedBody(c.body).getFirstQIndex(state) + c.qInMobilizer);
}

SimTK::UIndex SystemBuilder::uIndex(const SimTK::State& state, const std::string& name) const {
    const CoordinateInfo& c = independentCoordinate(name, "uIndex");
    return SimTK::UIndex(m_matter.getMobilizedBody(c.body).getFirstUIndex(state) + c.qInMobilizer);
}

double SystemBuilder::getCoordinateValue(const SimTK::State& state, const std::string& name) const {
    const CoordinateInfo& c = coordinate(name);
    if (c.isFollower()) return c.ratio * getCoordinateValue(state, c.follows) + 0.0;  // no -0
    return m_matter.getMobilizedBody(c.body).getOneQ(state, c.qInMobilizer);
}

CoordinateHandle SystemBuilder::coordinateHandle(const std::string& name) const {
    const CoordinateInfo& c = coordinate(name);
    const CoordinateInfo& root = c.isFollower() ? coordinate(c.follows) : c;
    CoordinateHandle h;
    h.m_matter = &m_matter;
    h.m_body = root.body;
    h.m_q = root.qInMobilizer;
    h.m_follower = c.isFollower();
    h.m_ratio = c.isFollower() ? c.ratio : 1.0;
    return h;
}

double SystemBuilder::getCoordinateSpeed(const SimTK::State& state, const std::string& name) const {
    const CoordinateInfo& c = coordinate(name);
    if (c.isFollower()) return c.ratio * getCoordinateSpeed(state, c.follows);
    return m_matter.getMobilizedBody(c.body).getOneU(state, c.qInMobilizer);
}

void SystemBuilder::addStation(StationInfo info) {
    m_stations.push_back(std::move(info));
}

SimTK::Vec3 SystemBuilder::calcStationLocation(const SimTK::State& state,
                                               const std::string& name) const {
    const StationInfo& s = station(name);
    return frame(s.body).calcPose(m_matter, state) * s.location;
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
