// Fuzz target: a sweep file through the entry point of `handexo sweep` short of running: read
// and expand the plan (as if the file sat in models/studies/, so that its study files resolve),
// then read its studies and check every parameter against them (ParametricStudy).

#include "FuzzSupport.h"
#include "handexo/base/XmlModel.h"
#include "handexo/studies/ParametricStudy.h"
#include "handexo/studies/StudyTypes.h"
#include "handexo/studies/Sweep.h"
#include "handexo/studies/SweepPlan.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const handexo::Registry registry = [] {
        handexo::Registry r;
        handexo::registerAllTypes(r);
        return r;
    }();
    const std::string xml(reinterpret_cast<const char*>(data), size);
    handexo::fuzz::expectCleanEnd([&] {
        const handexo::SweepPlan plan =
            handexo::readSweepString(xml, registry, HANDEXO_MODELS_DIR "/studies/fuzz_sweep.xml");
        const handexo::ParametricStudy study(plan, registry);
    });
    return 0;
}
