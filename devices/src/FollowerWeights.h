#pragma once
// The weight of a reduced gear train's followers (GearTrain form="reduced"): they are no Simbody
// bodies, so uniform gravity does not reach them; this element applies m g at each one's centre
// of mass through its BodyFrame (on the carrier, and the moment about its axis on the driver).

#include <vector>

#include "handexo/core/BodyFrame.h"

namespace handexo {

class FollowerWeights : public SimTK::Force::Custom::Implementation {
public:
    FollowerWeights(const SimTK::SimbodyMatterSubsystem& matter, std::vector<BodyFrame> followers,
                    const SimTK::Vec3& gravity);

    void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                   SimTK::Vector_<SimTK::Vec3>& particleForces,
                   SimTK::Vector& mobilityForces) const override;
    /// -sum m g . p_com, J (zero with the centres of mass at ground's origin).
    SimTK::Real calcPotentialEnergy(const SimTK::State& state) const override;
    /// Weights depend on the pose alone: Simbody keeps them while only velocities change.
    bool dependsOnlyOnPositions() const override { return true; }

private:
    const SimTK::SimbodyMatterSubsystem& m_matter;
    std::vector<BodyFrame> m_followers;
    SimTK::Vec3 m_gravity;
};

}  // namespace handexo
