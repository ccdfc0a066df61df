#pragma once
// Private: the Force::Custom through which a HillMuscle pulls on the bodies its path crosses.
// Includes Simbody; include from .cpp files only.

#include "handexo/core/StateVariables.h"
#include "handexo/core/SystemBuilder.h"
#include "handexo/muscles/MusclePath.h"

namespace handexo::detail {

/// Applies a tension T (N) along a muscle path, wrapped as MusclePath computes it at the state:
/// for every straight segment whose ends lie on different bodies, the point force T e_k on the
/// start point and -T e_k on the end point (e_k the unit vector from start to end), so the
/// path's ends are pulled together; a wrap's tangent points are points of the wrap's body, and a
/// moving point adds the generalized force of its own motion on its coordinate (PathForces.h).
/// T is a discrete variable of the force subsystem that invalidates Stage::Dynamics; its default
/// is 0 N. Generalized force on coordinate q: Q = -T dL/dq = r T (r the moment arm).
///
/// T may ramp: T(t) = T0 + (T1 - T0) clamp((t - t0) / d, 0, 1), a continuous function of time,
/// so a study can hand the muscle a new force without restarting the integrator.
class PathTensionImpl : public SimTK::Force::Custom::Implementation {
public:
    PathTensionImpl(const SimTK::SimbodyMatterSubsystem& matter,
                    const SimTK::GeneralForceSubsystem& forces, MusclePath path)
        : m_matter(matter), m_forces(forces), m_path(std::move(path)) {}

    void realizeTopology(SimTK::State& state) const override;
    void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                   SimTK::Vector_<SimTK::Vec3>& particleForces,
                   SimTK::Vector& mobilityForces) const override;
    SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }

    /// T0 -> T1 from t0 over d seconds (d = 0: a step to T1 at t0)
    struct Ramp {
        double from = 0, to = 0, start = 0, duration = 0;
        double at(double t) const;
    };

    double getTension(const SimTK::State& state) const;
    void setTension(SimTK::State& state, double tension) const;
    void setRamp(SimTK::State& state, const Ramp& ramp) const;
    const Ramp& getRamp(const SimTK::State& state) const;

private:
    const SimTK::SimbodyMatterSubsystem& m_matter;
    const SimTK::GeneralForceSubsystem& m_forces;
    MusclePath m_path;
    // where the tension lives in every State; set once in realizeTopology (Simbody's pattern)
    mutable SimTK::DiscreteVariableIndex m_tensionIndex;
};

}  // namespace handexo::detail
