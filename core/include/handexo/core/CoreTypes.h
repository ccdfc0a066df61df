#pragma once
/// \file
/// Registration of core's component types.

namespace handexo {

class Registry;

/// Body, PinJoint, WeldJoint, TwoAxisJoint, Marker, Gravity, CoordinateSpringDamper.
void registerCoreTypes(Registry& registry);

}  // namespace handexo
