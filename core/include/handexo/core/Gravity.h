#pragma once
/// \file
/// Uniform gravity on every body. Give at most one per model; without one there is no gravity.

#include "handexo/base/Component.h"

namespace handexo {

struct GravitySpec : SpecOf<GravitySpec> {
    static constexpr const char* kTypeName = "Gravity";
    Vec3 acceleration{0, -9.80665, 0};  ///< m/s^2, in ground
};

class Gravity : public ComponentOf<GravitySpec> {
public:
    using ComponentOf::ComponentOf;
    ComponentKind kind() const override { return ComponentKind::Force; }
    void addToSystem(SystemBuilder& builder) const override;
    static std::shared_ptr<const AttributeTable> attributes();
};

}  // namespace handexo
