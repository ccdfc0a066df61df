// A plugin of the project's own, for the tests: one setting type with one attribute, added to
// the command line's registry through the documented entry point.

#include "handexo/base/Plugin.h"
#include "handexo/base/Registry.h"

namespace {

struct ProbeSpec : handexo::SpecOf<ProbeSpec> {
    static constexpr const char* kTypeName = "PluginProbe";
    double gain = 2.5;  ///< a number, no unit
};

class Probe : public handexo::SettingOf<ProbeSpec> {
public:
    using SettingOf::SettingOf;
};

std::shared_ptr<const handexo::AttributeTable> probeAttributes() {
    auto t = handexo::AttributeTable::forRecord<ProbeSpec>();
    t->real<ProbeSpec>("gain", &ProbeSpec::gain).doc("a number the tests look for");
    return t;
}

}  // namespace

HANDEXO_PLUGIN(registry) {
    registry.add<ProbeSpec, Probe>("a setting registered by the tests' plugin", probeAttributes());
}
