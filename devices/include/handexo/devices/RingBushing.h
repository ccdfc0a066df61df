#pragma once
/// \file
/// The finger-ring contact of the paper (eq. 2, Table 2): three linear spring-dampers along the
/// axes of a ring frame, between a point on an exoskeleton ring and its partner on a phalanx.
///
/// \par Frames
/// R, the ring body (an exoskeleton part); F, the ring frame, fixed on R at `ring_location` with
/// orientation `ring_orientation` (x: the soft sliding direction along the finger; y, z: the two
/// stiff lateral directions); P, the finger body; S, the finger station on P. S is placed where
/// F's origin is at the initial assembly, so the bushing starts undeflected (x0 = y0 = z0 = 0).
///
/// \par Theory
/// Deflection d = R_GF^T (p_S - p_Fo), expressed in F, and its rate ddot taken in F. The force of
/// the finger on the ring, in F, is f = K d + C ddot with K = diag(kx, ky, kz), C = diag(cx, cy,
/// cz) (eq. 2). F's axes turn with the ring body (`axes_on="ring"`, a rigid ring) or with the
/// phalanx
/// (`axes_on="finger"`: x stays along the finger, which slides inside a padded ring), with F's
/// orientation at the assembly either way. f acts on the ring at the point of the frame's body
/// coincident with the other body's point and -f on the other at its point (f on R at the point
/// coincident with S, -f on P at S, for axes on the ring), so the element stores
/// V = 1/2 d^T K d and dissipates ddot^T C ddot, as Simbody's LinearBushing does for its
/// translational part. The dissipated energy is integrated as one continuous state.
/// Stiffness and damping are held in the State (Attribute::inState), as is the finger station
/// (placed at the assembly): a sweep may change them without rebuilding the system.

#include <array>

#include "handexo/base/Component.h"
#include "handexo/base/Output.h"

namespace SimTK {
class State;
}

namespace handexo {

struct RingBushingSpec : SpecOf<RingBushingSpec> {
    static constexpr const char* kTypeName = "RingBushing";
    std::string ring_body;           ///< exoskeleton part that carries the ring
    Vec3 ring_location{0, 0, 0};     ///< p_Ro_Fo, m, in R
    Vec3 ring_orientation{0, 0, 0};  ///< R_RF, body-fixed x-y-z angles, rad
    std::string finger_body;         ///< phalanx inside the ring
    /// "ring": the axes turn with the ring body; "finger": with the phalanx (x stays along it)
    std::string axes_on = "ring";
    Vec3 stiffness{500, 10000, 10000};  ///< kx ky kz, N/m (paper Table 2)
    Vec3 damping{80, 200, 200};         ///< cx cy cz, N*s/m (paper Table 2)
};

class Model;
class RingBushingImpl;

/// Everything the bushing reports at a State (realized to Velocity).
struct RingBushingOutputs {
    Vec3 deflection{};            ///< d, m, in F
    Vec3 deflectionRate{};        ///< ddot, m/s, in F
    Vec3 forceInRing{};           ///< f, force of the finger on the ring, N, in F
    Vec3 forceInGround{};         ///< the same force expressed in ground, N
    double potentialEnergy = 0;   ///< J
    double power = 0;             ///< dissipated power ddot^T C ddot, W
    double dissipatedEnergy = 0;  ///< J since the start of the run
    /// Power of the bushing's force on the ring body (f at its point of application), W; with
    /// powerOnFinger it sums to -(dV/dt + power).
    double powerOnRing = 0;
    /// Power of the bushing's force on the finger body (-f at its point), W: > 0 while the ring
    /// pushes the finger along its motion.
    double powerOnFinger = 0;
};

class RingBushing : public ComponentOf<RingBushingSpec> {
public:
    using ComponentOf::ComponentOf;
    ComponentKind kind() const override { return ComponentKind::Force; }
    void connect(ConnectContext& context) override;
    std::vector<std::string> requiredBodies() const override {
        return {spec().ring_body, spec().finger_body};
    }
    void addToSystem(SystemBuilder& builder) const override;
    void initState(const Model& model, SimTK::State& state) const override;
    void describe(const Model& model, const SimTK::State& state,
                  nlohmann::json& out) const override;

    /// Resolves this bushing's Simbody element once, for fast evaluation during a run.
    class Handle {
    public:
        RingBushingOutputs calcOutputs(const SimTK::State& state) const;
        /// The ring frame's origin (the ring centre) in ground, m (state realized to Position).
        Vec3 ringCentreInGround(const SimTK::State& state) const;
        /// `v` (in the ring frame F) expressed in ground, at `state` (Position).
        Vec3 ringFrameToGround(const SimTK::State& state, const Vec3& v) const;

    private:
        friend class RingBushing;
        explicit Handle(const RingBushingImpl* impl) : m_impl(impl) {}
        const RingBushingImpl* m_impl;
    };
    Handle bind(const Model& model) const;
    /// The same, while the system is being built (for components that read the bushing).
    Handle bind(const SystemBuilder& built) const;

    static std::shared_ptr<const AttributeTable> attributes();
    /// deflection, deflection_rate, force (in F), force_ground, potential_energy, power
    /// (dissipated), dissipated_energy, power_on_ring, power_on_finger, ring_centre.
    static std::shared_ptr<const OutputTable> outputs();
};

}  // namespace handexo
