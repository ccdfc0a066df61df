#pragma once
/// \file
/// A named point (station) fixed on a body, e.g. a ring attachment or a landmark.

#include "handexo/base/Component.h"

namespace handexo {

struct MarkerSpec : SpecOf<MarkerSpec> {
    static constexpr const char* kTypeName = "Marker";
    std::string body;        ///< body the point is fixed on, or "ground"
    Vec3 location{0, 0, 0};  ///< p_Bo_S, m, in the body frame
};

class Marker : public ComponentOf<MarkerSpec> {
public:
    using ComponentOf::ComponentOf;
    ComponentKind kind() const override { return ComponentKind::Marker; }
    void connect(ConnectContext& context) override;
    std::vector<std::string> requiredBodies() const override { return {spec().body}; }
    void addToSystem(SystemBuilder& builder) const override;
    void describe(const Model& model, const SimTK::State& state,
                  nlohmann::json& out) const override;
    static std::shared_ptr<const AttributeTable> attributes();
};

}  // namespace handexo
