#include "handexo/core/CoreTypes.h"

#include "handexo/base/Registry.h"
#include "handexo/core/Body.h"
#include "handexo/core/CoordinateSpringDamper.h"
#include "handexo/core/Gravity.h"
#include "handexo/core/Marker.h"
#include "handexo/core/PinJoint.h"
#include "handexo/core/TwoAxisJoint.h"
#include "handexo/core/WeldJoint.h"

namespace handexo {

void registerCoreTypes(Registry& r) {
    r.add<BodySpec, Body>("rigid body: mass, centre of mass, inertia", Body::attributes(),
                          Body::outputs());
    r.add<PinJointSpec, PinJoint>("one rotation of the child about an axis", PinJoint::attributes(),
                                  PinJoint::outputs());
    r.add<WeldJointSpec, WeldJoint>("child fixed to the parent", WeldJoint::attributes());
    r.add<TwoAxisJointSpec, TwoAxisJoint>("two successive rotations (MCP, CMC)",
                                          TwoAxisJoint::attributes(), TwoAxisJoint::outputs());
    r.add<MarkerSpec, Marker>("named point fixed on a body", Marker::attributes(),
                              Marker::outputs());
    r.add<GravitySpec, Gravity>("uniform gravity", Gravity::attributes());
    r.add<CoordinateSpringDamperSpec, CoordinateSpringDamper>(
        "passive joint stiffness and damping on a coordinate",
        CoordinateSpringDamper::attributes());
}

}  // namespace handexo
