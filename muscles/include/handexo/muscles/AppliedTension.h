#pragma once
/// \file
/// The tension a Muscle applies to the system, as a study sets it in a State.

namespace SimTK {
class State;
}

namespace handexo {

namespace detail {
class PathTensionImpl;
}

/// A handle on one muscle's applied tension T (N): a discrete variable of the State
/// (Stage::Dynamics; default 0 N) read by the muscle's Force::Custom, which pulls the path's
/// bodies with T along every segment. Setting it invalidates Stage::Dynamics of that State only.
/// Get one from Muscle::bindTension once; set() and get() then look nothing up. Valid while
/// the Model it came from lives. T < 0 (pushing) is applied as given.
///
/// T may also ramp linearly in time (rampTo): T is then a continuous function of the State's time,
/// so a study can hand a muscle each new force without an integrator restart (a restart costs an
/// implicit integrator its step size and order; HybridStudy relies on this).
class AppliedTension {
public:
    AppliedTension() = default;

    /// Sets T, N, at all times.
    void set(SimTK::State& state, double tension) const;
    /// From the state's time t, T goes linearly from its value at t to `tension` (N) over
    /// `duration` seconds (> 0), then stays there.
    void rampTo(SimTK::State& state, double tension, double duration) const;
    /// T at the state's time, N.
    double get(const SimTK::State& state) const;
    bool isBound() const { return m_force != nullptr; }

private:
    friend class Muscle;
    explicit AppliedTension(const detail::PathTensionImpl& force) : m_force(&force) {}

    const detail::PathTensionImpl* m_force = nullptr;
};

}  // namespace handexo
