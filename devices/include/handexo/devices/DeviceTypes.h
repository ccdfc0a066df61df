#pragma once
/// \file
/// Registers the exoskeleton's component types: GearTrain, Motor, RingBushing, LoadCell.

namespace handexo {
class Registry;
void registerDeviceTypes(Registry& registry);
}  // namespace handexo
