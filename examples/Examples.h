#pragma once
// The four examples' registration functions; ExamplesPlugin.cpp calls them all.

namespace handexo {
class Registry;
}

namespace examples {
void registerImpedanceController(handexo::Registry& registry);  // (a) a control law
void registerLinearMuscle(handexo::Registry& registry);         // (b) a muscle model
void registerRingPeakForce(handexo::Registry& registry);        // (c) a per-frame analysis
void registerRingForceGauge(handexo::Registry& registry);       // (d) a device component
}  // namespace examples
