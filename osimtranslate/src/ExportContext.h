#pragma once
// What every step of the export shares: the built handexo model, the OpenSim model being
// filled, and the notes.

#include <set>
#include <string>

#include "handexo/core/Model.h"
#include "handexo/osimtranslate/ExportOsim.h"

namespace handexo::osimexport {

class ExportContext {
public:
    ExportContext(const Model& model, ExportedModel& out) : m_model(model), m_out(out) {}

    const Model& model() const { return m_model; }
    OsimModel& osim() { return m_out.model; }
    /// The OpenSim body named `name` (ground included); nullptr when there is none.
    OsimBody* body(const std::string& name);

    void note(TranslationNoteKind kind, const Component& c, const std::string& what);
    /// Marks `c` as exported (exportUnmatched notes the others).
    void done(const Component& c) { m_done.insert(&c); }
    bool isDone(const Component& c) const { return m_done.count(&c) > 0; }

private:
    const Model& m_model;
    ExportedModel& m_out;
    std::set<const Component*> m_done;
};

/// The steps, in order; each exports the components of its kinds and marks them done.
void exportBodies(ExportContext& context);
void exportJoints(ExportContext& context);
void exportWrapObjects(ExportContext& context);
void exportForces(ExportContext& context);
void exportMuscles(ExportContext& context);

}  // namespace handexo::osimexport
