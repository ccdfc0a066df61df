#pragma once
// The Simbody force element behind RingBushing (see RingBushing.h for the theory).

#include "handexo/core/BodyFrame.h"
#include "handexo/core/StateParameter.h"
#include "handexo/core/StateVariables.h"
#include "handexo/devices/RingBushing.h"

namespace handexo {

class RingBushingImpl : public SimTK::Force::Custom::Implementation {
public:
    /// The ring body may be a geared follower (BodyFrame.h); so may the finger's.
    /// `stiffness` and `damping` are the State-held kx ky kz and cx cy cz.
    RingBushingImpl(const SimTK::GeneralForceSubsystem& forces, const BodyFrame& ring,
                    const SimTK::Transform& X_RF, const BodyFrame& finger, StateParameter stiffness,
                    StateParameter damping, bool frameOnFinger);

    void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                   SimTK::Vector_<SimTK::Vec3>& particleForces,
                   SimTK::Vector& mobilityForces) const override;
    SimTK::Real calcPotentialEnergy(const SimTK::State& state) const override;
    void realizeTopology(SimTK::State& state) const override;
    void realizeAcceleration(const SimTK::State& state) const override;

    /// Places the finger station at the ring frame's origin at the state's pose (realized to
    /// Position), so the bushing is undeflected there.
    void placeFingerStation(SimTK::State& state) const;
    RingBushingOutputs calcOutputs(const SimTK::State& state) const;
    SimTK::Vec3 getFingerStation(const SimTK::State& state) const;
    /// X_GF, the ring frame in ground (state realized to Position).
    SimTK::Transform calcRingFrame(const SimTK::State& state) const;
    /// The same, from the two bodies' poses.
    SimTK::Transform calcRingFrame(const SimTK::State& state, const SimTK::Transform& X_GR,
                                   const SimTK::Transform& X_GP) const;

private:
    struct Kinematics {
        BodyPlacement ring, finger;  // the ring body and the finger body
        SimTK::Transform X_GF;       // the bushing frame, origin at the ring centre
        SimTK::Vec3 p_PS;            // finger station in P
        SimTK::Vec3 onRing;          // where f acts on R, in R
        SimTK::Vec3 onFinger;        // where -f acts on P, in P
        SimTK::Vec3 d, dDot;         // in F
    };
    Kinematics calcKinematics(const SimTK::State& state) const;
    // the kinematics and eq. 2's force (in F), computed once per realized velocity state (the
    // force element, the load cell and the energy rate all ask for them)
    struct Evaluated {
        Kinematics k;
        SimTK::Vec3 f_F;
    };
    const Evaluated& evaluate(const SimTK::State& state) const;

    const SimTK::GeneralForceSubsystem& m_forces;
    BodyFrame m_ring, m_finger;
    const SimTK::SimbodyMatterSubsystem& m_matter;
    SimTK::Transform m_X_RF;
    StateParameter m_stiffness, m_damping;
    bool m_frameOnFinger;
    // topology resources, allocated once in realizeTopology (Simbody's own pattern)
    mutable SimTK::DiscreteVariableIndex m_stationIndex, m_fingerFrameIndex;
    mutable SimTK::CacheEntryIndex m_evaluatedIndex;
    mutable SimTK::ZIndex m_energyIndex;
};

}  // namespace handexo
