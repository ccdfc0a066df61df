#include "handexo/osimtranslate/OsimInclude.h"

#include "handexo/base/Registry.h"
#include "handexo/osimtranslate/ImportOsim.h"

namespace handexo {

namespace {

ModelSpec readIncludedOsim(const std::string& path) {
    ImportedModel imported = importOsimFile(path);
    for (const TranslationNote& note : imported.notes)
        if (note.kind != TranslationNoteKind::DisplayOnly)
            imported.spec.warnings.push_back(note.str());
    return std::move(imported.spec);
}

}  // namespace

void registerOsimInclude(Registry& registry) {
    registry.addIncludeFormat(
        {".osim", "an OpenSim model (any version 10901-40600), translated", readIncludedOsim});
}

}  // namespace handexo
