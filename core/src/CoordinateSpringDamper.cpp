#include "handexo/core/CoordinateSpringDamper.h"

#include "handexo/base/PhysicalLimits.h"
#include "handexo/core/SystemBuilder.h"

namespace handexo {

std::shared_ptr<const AttributeTable> CoordinateSpringDamper::attributes() {
    using S = CoordinateSpringDamperSpec;
    auto t = AttributeTable::forRecord<S>();
    t->text("coordinate", &S::coordinate).required().doc("the coordinate it acts on");
    t->real("stiffness", &S::stiffness)
        .unit("N*m/rad")
        .bounds(Bounds::closed(0, limits::kRotationalStiffness))
        .doc("passive stiffness k");
    t->real("damping", &S::damping)
        .unit("N*m*s/rad")
        .bounds(Bounds::closed(0, limits::kRotationalDamping))
        .doc("passive damping c");
    t->angle("rest_value", &S::rest_value)
        .bounds(Bounds::within(limits::kAngle))
        .doc("angle q0 where the spring is relaxed");
    return t;
}

void CoordinateSpringDamper::connect(ConnectContext& context) {
    const Component* joint = context.findJointOfCoordinate(spec().coordinate);
    m_joint = joint ? joint->name() : "";
    if (m_joint.empty())
        error(context.diagnostics(), "coordinate '" + spec().coordinate + "' belongs to no joint");
}

void CoordinateSpringDamper::addToSystem(SystemBuilder& builder) const {
    const CoordinateInfo& c = builder.independentCoordinate(spec().coordinate, name());
    SimTK::MobilizedBody& body = builder.matter().updMobilizedBody(c.body);
    // Simbody's own elements: a linear spring and a linear damper on one mobility
    SimTK::Force::MobilityLinearSpring spring(builder.forces(), body,
                                              SimTK::MobilizerUIndex(c.qInMobilizer),
                                              spec().stiffness, spec().rest_value);
    SimTK::Force::MobilityLinearDamper damper(
        builder.forces(), body, SimTK::MobilizerUIndex(c.qInMobilizer), spec().damping);
    builder.addForce(name(), spring.getForceIndex());
    builder.addForce(name() + "/damper", damper.getForceIndex());
}

}  // namespace handexo
