#pragma once
/// \file
/// Passive joint viscoelasticity on one coordinate: tau = -k (q - q0) - c q_dot (N*m, for an
/// angle). For the passive joints of the thumb, which the paper moves only through its ring and
/// the FDI ulnar head: without it a free thumb chain swings undamped.

#include "handexo/base/Component.h"

namespace handexo {

struct CoordinateSpringDamperSpec : SpecOf<CoordinateSpringDamperSpec> {
    static constexpr const char* kTypeName = "CoordinateSpringDamper";
    std::string coordinate;  ///< a pin coordinate
    double stiffness = 0;    ///< k, N*m/rad
    double damping = 0;      ///< c, N*m*s/rad
    double rest_value = 0;   ///< q0, rad
};

class CoordinateSpringDamper : public ComponentOf<CoordinateSpringDamperSpec> {
public:
    using ComponentOf::ComponentOf;
    ComponentKind kind() const override { return ComponentKind::Force; }
    void connect(ConnectContext& context) override;
    std::vector<std::string> requiredComponents() const override { return {m_joint}; }
    void addToSystem(SystemBuilder& builder) const override;
    static std::shared_ptr<const AttributeTable> attributes();

private:
    std::string m_joint;
};

}  // namespace handexo
