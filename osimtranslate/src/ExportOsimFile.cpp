#include "handexo/osimtranslate/ExportOsimFile.h"

#include <filesystem>
#include <ostream>

#include "handexo/base/XmlModel.h"
#include "handexo/core/Model.h"
#include "handexo/opensim/WriteOsim.h"
#include "handexo/osimtranslate/ExportOsim.h"

namespace handexo {

void exportOsimToFile(const ExportOsimFileOptions& options, const Registry& registry,
                      std::ostream& warnings) {
    const Model model(readModelFile(options.input, registry), registry);
    const ExportedModel exported =
        exportOsim(model, std::filesystem::path(options.input).stem().string());
    std::vector<Diagnostic> errors;
    for (const TranslationNote& n : exported.notes) {
        if (options.strict && n.kind == TranslationNoteKind::LeftOut)
            errors.push_back(n.diagnostic());
        else if (n.kind != TranslationNoteKind::DisplayOnly)
            warnings << n.str() << '\n';
    }
    if (!errors.empty()) throw InputError(errors);
    writeOsim(exported.model, options.output);
}

}  // namespace handexo
