#include "ExportContext.h"

namespace handexo::osimexport {

OsimBody* ExportContext::body(const std::string& name) {
    if (name == "ground") return &m_out.model.ground;
    for (OsimBody& b : m_out.model.bodies)
        if (b.name == name) return &b;
    return nullptr;
}

void ExportContext::note(TranslationNoteKind kind, const Component& c, const std::string& what) {
    m_out.notes.push_back({kind, c.location(), c.typeName(), c.name(), what});
}

}  // namespace handexo::osimexport
