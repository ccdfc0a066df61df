#pragma once
/// \file
/// A rigid body: mass, centre of mass and inertia. A body enters the system through the joint
/// that names it as its child; every body needs exactly one such joint.
///
/// Frames: B, the body frame. The centre of mass and the inertia are given in B.
///
/// \par Geometry
/// Optional `<Geometry>` children say what the body looks like (Geometry.h); they are drawn by
/// the viewer and play no part in the dynamics.

#include "handexo/base/Component.h"
#include "handexo/base/Output.h"
#include "handexo/core/Geometry.h"

namespace SimTK {
template <class P>
class MassProperties_;
typedef MassProperties_<double> MassProperties;
class SimbodyMatterSubsystem;
}  // namespace SimTK

namespace handexo {

class BodyFrame;

struct BodySpec : SpecOf<BodySpec> {
    static constexpr const char* kTypeName = "Body";
    double mass = 0;               ///< kg, >= 0 (0 only for massless intermediate frames)
    Vec3 center_of_mass{0, 0, 0};  ///< p_Bo_Bcm, m, in B
    Inertia6 inertia{0, 0, 0,
                     0, 0, 0};  ///< about the centre of mass, in B: Ixx Iyy Izz Ixy Ixz Iyz
    std::vector<GeometrySpec> geometry;  ///< what it looks like (none: the viewer's default)
};

class Body : public ComponentOf<BodySpec> {
public:
    /// The name that always refers to Simbody's ground body.
    static constexpr const char* kGround = kGroundName;

    using ComponentOf::ComponentOf;
    ComponentKind kind() const override { return ComponentKind::Body; }
    void validate(Diagnostics& diagnostics) const override;
    void addToSystem(SystemBuilder&) const override {}
    /// Simbody mass properties about the body origin.
    SimTK::MassProperties massProperties() const;

    /// Where the body is, at a State (realized to Position); mobilized bodies and geared
    /// followers alike.
    class Handle {
    public:
        /// p_GBo, m: the body frame's origin in ground.
        Vec3 calcPosition(const SimTK::State& state) const;
        /// R_GB as a unit quaternion (w, x, y, z), w >= 0.
        Quaternion calcOrientation(const SimTK::State& state) const;

    private:
        friend class Body;
        Handle(const SimTK::SimbodyMatterSubsystem& matter, const BodyFrame& frame)
            : m_matter(&matter), m_frame(&frame) {}
        const SimTK::SimbodyMatterSubsystem* m_matter;
        const BodyFrame* m_frame;
    };
    Handle bind(const Model& model) const;

    static std::shared_ptr<const AttributeTable> attributes();
    /// position, orientation (in ground).
    static std::shared_ptr<const OutputTable> outputs();
};

/// Why `I` (about the centre of mass) is not a physical inertia, or "" when it is one: it must be
/// symmetric positive definite and satisfy the triangle inequality (all zero is allowed).
std::string inertiaProblem(const Inertia6& I);

}  // namespace handexo
