#include "handexo/osimtranslate/ImportOsim.h"

#include "ImportContext.h"
#include "handexo/core/Gravity.h"
#include "handexo/opensim/ReadOsim.h"

namespace handexo {

namespace {

// the reader's omissions: what OpenSim uses is left out; display settings are drawing only;
// what OpenSim 4 does not read either is no loss
void keepReaderOmissions(const OsimModel& model, std::vector<TranslationNote>& notes) {
    for (const OsimOmission& o : model.omissions) {
        if (o.kind == OsimOmissionKind::NotRead) continue;
        const TranslationNoteKind kind = o.kind == OsimOmissionKind::Unsupported
                                             ? TranslationNoteKind::LeftOut
                                             : TranslationNoteKind::DisplayOnly;
        notes.push_back({kind, o.where, o.element, o.name, o.what});
    }
}

void importGravity(osimport::ImportContext& context) {
    auto& g = context.add<GravitySpec>("Model", "gravity", {context.model().sourceFile, 0});
    g.acceleration = context.model().gravity;
}

}  // namespace

ImportedModel importOsim(const OsimModel& model, const ImportOsimOptions& options) {
    ImportedModel out;
    out.spec.sourceFile = model.sourceFile;
    keepReaderOmissions(model, out.notes);
    osimport::ImportContext context(model, options, out);
    context.reserveNames();
    importGravity(context);
    osimport::importBodies(context);
    osimport::importJoints(context);
    osimport::importWrapObjects(context);
    osimport::importConstraints(context);
    osimport::importForces(context);
    osimport::importMuscles(context);
    osimport::importMarkers(context);
    return out;
}

ImportedModel importOsimFile(const std::string& path, const ImportOsimOptions& options) {
    ReadOsimOptions read;
    read.applyRenamedDefaults = options.applyRenamedDefaults;
    return importOsim(readOsim(path, read), options);
}

}  // namespace handexo
