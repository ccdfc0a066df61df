#include "handexo/osimtranslate/ExportOsimFile.h"

#include <filesystem>
#include <ostream>

#include "handexo/base/XmlModel.h"
#include "handexo/core/Model.h"
#include "handexo/opensim/WriteOsim.h"
#include "handexo/osimtranslate/ExportMotion.h"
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
    // the motion first: states that do not fit the model leave no .osim behind either
    Table motion;
    if (!options.motion.empty()) {
        motion = calcOsimMotion(model, readTable(options.motion), options.motion);
        motion.name = std::filesystem::path(options.output).stem().string();
    }
    writeOsim(exported.model, options.output);
    if (!options.motion.empty()) writeSto(motion, motionFileOf(options));
}

std::string motionFileOf(const ExportOsimFileOptions& options) {
    return std::filesystem::path(options.output).replace_extension(".mot").string();
}

}  // namespace handexo
