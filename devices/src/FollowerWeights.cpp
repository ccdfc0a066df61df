#include "FollowerWeights.h"

namespace handexo {

FollowerWeights::FollowerWeights(const SimTK::SimbodyMatterSubsystem& matter,
                                 std::vector<BodyFrame> followers, const SimTK::Vec3& gravity)
    : m_matter(matter), m_followers(std::move(followers)), m_gravity(gravity) {}

void FollowerWeights::calcForce(const SimTK::State& state,
                                SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                                SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector& mobilityForces) const {
    for (const BodyFrame& f : m_followers) {
        const SimTK::MassProperties& mass = f.gear().mass;
        f.applyForceToStation(m_matter, state, f.calcPlacement(m_matter, state),
                              mass.getMassCenter(), mass.getMass() * m_gravity, bodyForces,
                              mobilityForces);
    }
}

SimTK::Real FollowerWeights::calcPotentialEnergy(const SimTK::State& state) const {
    SimTK::Real energy = 0;
    for (const BodyFrame& f : m_followers) {
        const SimTK::MassProperties& mass = f.gear().mass;
        energy -=
            mass.getMass() * ~m_gravity * (f.calcPose(m_matter, state) * mass.getMassCenter());
    }
    return energy;
}

}  // namespace handexo
