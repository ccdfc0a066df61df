#pragma once
// What every step of the translation shares: the OpenSim model, the handexo model being written,
// the notes, and the names given out (unique in the handexo model).

#include <map>
#include <set>
#include <string>

#include "handexo/osimtranslate/ImportOsim.h"

namespace handexo::osimport {

class ImportContext {
public:
    ImportContext(const OsimModel& model, const ImportOsimOptions& options, ImportedModel& out)
        : m_model(model), m_options(options), m_out(out) {}

    const OsimModel& model() const { return m_model; }
    const ImportOsimOptions& options() const { return m_options; }
    ModelSpec& spec() { return m_out.spec; }

    /// Adds a component of spec type S named `name` (renamed when taken, with a note), at
    /// `where`, and returns it. A wrap object `yields`: it is renamed, not the body, joint,
    /// muscle, constraint, force or marker of the same name added after it (reserveNames).
    template <class S>
    S& add(const std::string& element, const std::string& name, const SourceLocation& where,
           bool yields = false) {
        S& s = m_out.spec.add(S{});
        s.name = claimName(element, name, where, S::kTypeName, yields);
        s.where = where;
        return s;
    }
    /// The names of the model's components other than wrap objects, which keep theirs.
    void reserveNames();

    /// The handexo name of the wrap object called `name` in the .osim ("" when none was added).
    std::string wrapObjectName(const std::string& name) const;
    void setWrapObjectName(const std::string& osim, const std::string& handexo);

    void leftOut(const SourceLocation& where, const std::string& element, const std::string& name,
                 const std::string& what);
    void displayOnly(const SourceLocation& where, const std::string& element,
                     const std::string& name, const std::string& what);
    void substituted(const SourceLocation& where, const std::string& element,
                     const std::string& name, const std::string& what);

private:
    std::string claimName(const std::string& element, const std::string& name,
                          const SourceLocation& where, const std::string& type, bool yields);
    void note(TranslationNoteKind kind, const SourceLocation& where, const std::string& element,
              const std::string& name, const std::string& what);

    const OsimModel& m_model;
    const ImportOsimOptions& m_options;
    ImportedModel& m_out;
    std::set<std::string> m_names;
    std::set<std::string> m_reserved;
    std::map<std::string, std::string> m_wrapObjects;
};

/// The steps, in the order the handexo model lists their components.
void importBodies(ImportContext& context);
void importWrapObjects(ImportContext& context);
void importJoints(ImportContext& context);
void importConstraints(ImportContext& context);
void importForces(ImportContext& context);
void importMuscles(ImportContext& context);
void importMarkers(ImportContext& context);

}  // namespace handexo::osimport
