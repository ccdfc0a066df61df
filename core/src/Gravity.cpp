#include "handexo/core/Gravity.h"

#include "handexo/base/PhysicalLimits.h"
#include "handexo/core/SystemBuilder.h"

namespace handexo {

std::shared_ptr<const AttributeTable> Gravity::attributes() {
    auto t = AttributeTable::forRecord<GravitySpec>();
    t->vec3("acceleration", &GravitySpec::acceleration)
        .unit("m/s^2")
        .bounds(Bounds::within(limits::kAcceleration))
        .doc("gravitational acceleration in ground");
    return t;
}

void Gravity::addToSystem(SystemBuilder& builder) const {
    const auto& g = spec().acceleration;
    SimTK::Force::UniformGravity gravity(builder.forces(), builder.matter(),
                                         SimTK::Vec3(g[0], g[1], g[2]));
    builder.addForce(name(), gravity.getForceIndex());
}

}  // namespace handexo
