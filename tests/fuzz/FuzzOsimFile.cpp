// Fuzz target: an OpenSim model file through readOsim (the file's read limits included), and a
// model it reads through writeOsim and readOsim again, which must give the same model, and
// through importOsim (the translation into a handexo model).

#include <cstdio>

#include "FuzzSupport.h"
#include "handexo/opensim/ReadOsim.h"
#include "handexo/opensim/WriteOsim.h"
#include "handexo/osimtranslate/ImportOsim.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::filesystem::path path = handexo::fuzz::scratch() / "model.osim";
    handexo::fuzz::writeInput(path, data, size);
    handexo::fuzz::expectCleanEnd([&] {
        const handexo::OsimModel model = handexo::readOsim(path.string());
        const handexo::OsimModel back =
            handexo::readOsimString(handexo::writeOsimString(model), "written.osim");
        const std::vector<std::string> differences = handexo::compareOsimModels(model, back);
        if (!differences.empty()) {
            std::fprintf(stderr, "fuzz finding: the written model reads back differently: %s\n",
                         differences.front().c_str());
            std::abort();
        }
        handexo::importOsim(model);
    });
    return 0;
}
