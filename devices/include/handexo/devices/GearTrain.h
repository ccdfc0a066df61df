#pragma once
/// \file
/// Meshing gears on pin joints. Each `<Mesh>` ties a driven coordinate to a driver:
/// q_driven = ratio * q_driver (rad); two equal meshing gears turn with ratio -1. The
/// exoskeleton's three equal gears (motor, index part, thumb part) are two meshes, leaving one
/// independent degree of freedom at the motor gear.
///
/// Three forms of the same equations:
/// - "coupler": a Simbody `Constraint::CoordinateCoupler` per mesh (a general Function);
/// - "linear": the equation as a direct `Constraint::Custom` (fewer operations per realize);
/// - "reduced": no constraint and no mobilized body for the driven gears. Each driven gear is a
///   geared follower (core/BodyFrame.h) that turns with the driver; its moment of inertia about
///   its axis, times ratio^2, is added to the driver's body (as a disc on the driver's axis), and
///   its weight is applied through the gears. This is exact while the gears' carrier and the
///   driver's parent are fixed to ground (welds only), which the build checks; the driven
///   coordinates then have no mobility of their own (a motor or spring cannot act on them, and
///   no joint can hang from a driven gear). It is the cheapest form: one mobility instead of
///   three mobilities and two constraint equations.

#include <map>
#include <optional>

#include "handexo/base/Component.h"

namespace handexo {

class PinJoint;

/// One pair of meshing gears.
struct GearMesh : Record {
    std::string driver;  ///< coordinate of the driving gear (rad)
    std::string driven;  ///< coordinate of the driven gear (rad)
    double ratio = -1;   ///< q_driven / q_driver, dimensionless (-1: equal meshing gears)
};

struct GearTrainSpec : SpecOf<GearTrainSpec> {
    static constexpr const char* kTypeName = "GearTrain";
    std::string device = "exoskeleton";  ///< name used in the summary key independent_dofs_<device>
    /// "coupler", "linear" or "reduced" (see the file comment)
    std::string form = "coupler";
    std::vector<GearMesh> meshes;
};

class GearTrain : public ComponentOf<GearTrainSpec> {
public:
    using ComponentOf::ComponentOf;
    ComponentKind kind() const override { return ComponentKind::Constraint; }
    void validate(Diagnostics& diagnostics) const override;
    void connect(ConnectContext& context) override;
    std::vector<std::string> requiredComponents() const override { return m_joints; }
    void prepare(SystemBuilder& builder) const override;
    void addToSystem(SystemBuilder& builder) const override;
    void describe(const Model& model, const SimTK::State& state,
                  nlohmann::json& out) const override;
    void summarize(const Model& model, const SimTK::State& state,
                   nlohmann::json& summary) const override;

    /// The coordinates the gears turn, in mesh order without repeats.
    std::vector<std::string> coordinates() const;
    /// Mobilities of the gear coordinates less the rank of the coupling constraints at `state`.
    int calcIndependentDofs(const Model& model, const SimTK::State& state) const;

    static std::shared_ptr<const AttributeTable> attributes();

private:
    void addReduced(SystemBuilder& builder) const;

    std::vector<std::string> m_joints;  // joints that own the coordinates (resolved in connect)
    std::map<std::string, const PinJoint*> m_drivenJoints;  // driven coordinate -> its joint
    std::optional<Vec3> m_gravity;                          // the model's Gravity, if any
};

}  // namespace handexo
