#include "handexo/osimtranslate/ExportOsim.h"

#include "ExportContext.h"

namespace handexo {

namespace {

// what no step exported: the exoskeleton's parts, controllers, study elements, spring-dampers,
// a plugin's types
void noteUnmatched(osimexport::ExportContext& context) {
    for (const auto& c : context.model().components())
        if (!context.isDone(*c))
            context.note(TranslationNoteKind::LeftOut, *c,
                         c->typeName() == "CoordinateSpringDamper"
                             ? "no OpenSim element handexo writes (OpenSim's "
                               "SpringGeneralizedForce): left out of the .osim"
                             : "no OpenSim equivalent: left out of the .osim");
}

}  // namespace

ExportedModel exportOsim(const Model& model, const std::string& name) {
    ExportedModel out;
    out.model.name = name;
    out.model.credits = "exported by handexo from " + model.spec().sourceFile;
    out.model.publications = "";
    out.model.gravity = {0, 0, 0};  // a handexo model without <Gravity> has none
    out.model.sourceFile = model.spec().sourceFile;
    osimexport::ExportContext context(model, out);
    osimexport::exportBodies(context);
    osimexport::exportJoints(context);
    osimexport::exportWrapObjects(context);
    osimexport::exportForces(context);
    osimexport::exportMuscles(context);
    noteUnmatched(context);
    return out;
}

}  // namespace handexo
