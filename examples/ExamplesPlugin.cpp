// The examples as one plugin: `handexo --plugin libhandexo_examples.so COMMAND` adds their four
// types to every command (handexo/base/Plugin.h documents the entry point).

#include "Examples.h"
#include "handexo/base/Plugin.h"

HANDEXO_PLUGIN(registry) {
    examples::registerImpedanceController(registry);
    examples::registerLinearMuscle(registry);
    examples::registerRingPeakForce(registry);
    examples::registerRingForceGauge(registry);
}
