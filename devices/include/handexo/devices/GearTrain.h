#pragma once
/// \file
/// Meshing gears on pin joints, coupled by Simbody `Constraint::CoordinateCoupler`s. Each `<Mesh>`
/// ties a driven coordinate to a driver: q_driven = ratio * q_driver (rad); two equal meshing
/// gears turn with ratio -1. The exoskeleton's three equal gears (motor, index part, thumb part)
/// are two meshes, leaving one independent degree of freedom at the motor gear.

#include "handexo/core/Component.h"

namespace handexo {

/// One pair of meshing gears.
struct GearMesh : Record {
    std::string driver;  ///< coordinate of the driving gear (rad)
    std::string driven;  ///< coordinate of the driven gear (rad)
    double ratio = -1;   ///< q_driven / q_driver, dimensionless (-1: equal meshing gears)
};

struct GearTrainSpec : SpecOf<GearTrainSpec> {
    static constexpr const char* kTypeName = "GearTrain";
    std::string device = "exoskeleton";  ///< name used in the summary key independent_dofs_<device>
    /// "coupler": Simbody Constraint::CoordinateCoupler with a linear Function; "linear": the same
    /// equation q_driven - ratio q_driver = 0 as a direct Constraint::Custom (fewer operations)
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
    std::vector<std::string> m_joints;  // joints that own the coordinates (resolved in connect)
};

}  // namespace handexo
