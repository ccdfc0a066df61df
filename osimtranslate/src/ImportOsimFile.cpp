#include "handexo/osimtranslate/ImportOsimFile.h"

#include <filesystem>
#include <ostream>

#include "handexo/base/AtomicFile.h"
#include "handexo/base/XmlModel.h"
#include "handexo/core/Body.h"
#include "handexo/core/Model.h"
#include "handexo/opensim/ReadOsim.h"
#include "handexo/osimtranslate/ImportOsim.h"

namespace handexo {

namespace {

std::string folderOf(const std::string& file) {
    const std::string folder = std::filesystem::path(file).parent_path().string();
    return folder.empty() ? "." : folder;
}

// the meshes (absolute in the translation) relative to the written file's folder
ModelSpec withRelativeMeshes(const ModelSpec& spec, const std::string& output) {
    namespace fs = std::filesystem;
    const fs::path folder = fs::absolute(folderOf(output)).lexically_normal();
    ModelSpec out = spec;
    for (std::size_t i = 0; i < out.size(); ++i)
        if (auto* body = dynamic_cast<BodySpec*>(&out.upd(i)))
            for (GeometrySpec& g : body->geometry)
                g.file = fs::path(g.file).lexically_relative(folder).string();
    return out;
}

// --strict: every element left out is an error, all of them at once
void refuseLeftOut(const std::vector<TranslationNote>& notes) {
    std::vector<Diagnostic> errors;
    for (const TranslationNote& n : notesOf(notes, TranslationNoteKind::LeftOut))
        errors.push_back(n.diagnostic());
    if (!errors.empty()) throw InputError(errors);
}

void printNotes(const std::vector<TranslationNote>& notes, std::ostream& warnings) {
    std::size_t display = 0;
    for (const TranslationNote& n : notes) {
        if (n.kind == TranslationNoteKind::DisplayOnly)
            ++display;
        else
            warnings << n.str() << '\n';
    }
    if (display > 0)
        warnings << "handexo import: " << display
                 << " display settings and meshes left out (drawing only)\n";
}

// text for an XML comment, which may not hold "--"
std::string commentText(std::string s) {
    for (std::size_t at; (at = s.find("--")) != std::string::npos;) s.replace(at, 2, "- -");
    return s;
}

std::string withHeader(const std::string& xml, const OsimModel& model) {
    const std::string header =
        "<!-- " +
        commentText("Imported by `handexo import` from " + model.sourceFile + " (OpenSim model '" +
                    model.name + "', format version " + std::to_string(model.version) +
                    "). What was left out or substituted is printed by the import and listed "
                    "in docs/opensim.md.\n     Credits: " +
                    model.credits + "\n     Publications: " + model.publications) +
        " -->\n";
    const auto firstLine = xml.find('\n');
    return xml.substr(0, firstLine + 1) + header + xml.substr(firstLine + 1);
}

}  // namespace

void importOsimToFile(const ImportOsimFileOptions& options, const Registry& registry,
                      std::ostream& warnings) {
    ReadOsimOptions read;
    read.applyRenamedDefaults = options.applyRenamedDefaults;
    const OsimModel model = readOsim(options.input, read);
    ImportedModel imported = importOsim(model);
    if (options.strict) refuseLeftOut(imported.notes);
    // the translation must build, its errors at the .osim's lines, before anything is written
    Model built(imported.spec, registry);
    const std::string xml = withHeader(
        writeModelXml(withRelativeMeshes(imported.spec, options.output), registry), model);
    readModelString(xml, registry, options.output);
    printNotes(imported.notes, warnings);
    writeFileAtomically(options.output, xml);
    warnings << "handexo import: wrote " << options.output << " (" << imported.spec.size()
             << " components; " << notesOf(imported.notes, TranslationNoteKind::LeftOut).size()
             << " left out, " << notesOf(imported.notes, TranslationNoteKind::Substituted).size()
             << " substituted, " << notesOf(imported.notes, TranslationNoteKind::Renamed).size()
             << " renamed)\n";
}

}  // namespace handexo
