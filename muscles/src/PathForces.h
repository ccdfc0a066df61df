#pragma once
// The forces a tension T along a path applies (OpenSim's GeometryPath::produceForces): along
// every straight segment from station a to station b, T e (e the unit vector from a to b) at a
// and -T e at b, each on its station's body; a segment within one body cancels and is skipped,
// and a wrap's surface between R1 and R2 is no segment. A moving point also gets, on its
// coordinate's mobility, the generalized force of its motion on its body, f . dp/dq. Used by
// the muscle's Force::Custom (PathTensionForce.h) and, at T = 1, for the moment arms about
// coordinates that are not on pins. Private to muscles; includes Simbody.

#include "PathStations.h"

namespace handexo::detail {

class PathForceAccumulator {
public:
    /// Adds to `bodyForces` (one per mobilized body, in G, about each body's origin) and
    /// `mobilityForces` (one per u).
    PathForceAccumulator(const BoundPath& path, const SimTK::State& state, double tension,
                         SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                         SimTK::Vector& mobilityForces)
        : m_path(path),
          m_state(state),
          m_tension(tension),
          m_bodyForces(bodyForces),
          m_mobilityForces(mobilityForces) {}

    /// The next station of the path and the one before it (nullptr for the first); every
    /// station, in order.
    void add(const Station& s, const Station* previous);

private:
    void addMovingForce(const Station& s, const SimTK::Vec3& f_G);

    const BoundPath& m_path;
    const SimTK::State& m_state;
    double m_tension;
    SimTK::Vector_<SimTK::SpatialVec>& m_bodyForces;
    SimTK::Vector& m_mobilityForces;
};

}  // namespace handexo::detail
