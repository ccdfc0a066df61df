#include "ImportContext.h"

namespace handexo::osimport {

void ImportContext::reserveNames() {
    const OsimModel& m = m_model;
    for (const auto& b : m.bodies) m_reserved.insert(b.name);
    for (const auto& j : m.joints) m_reserved.insert(j.name);
    for (const auto& c : m.constraints) m_reserved.insert(c.name);
    for (const auto& f : m.coordinate_limit_forces) m_reserved.insert(f.name);
    for (const auto& x : m.muscles) m_reserved.insert(x.name);
    for (const auto& x : m.markers) m_reserved.insert(x.name);
}

std::string ImportContext::claimName(const std::string& element, const std::string& name,
                                     const SourceLocation& where, const std::string& type,
                                     bool yields) {
    // ground is Simbody's own body in handexo; any other name is free until taken (or, for a
    // component that yields, reserved)
    if (name != "ground" && !(yields && m_reserved.count(name)) && m_names.insert(name).second)
        return name;
    std::string suffix = type;
    for (char& c : suffix) c = char(std::tolower(static_cast<unsigned char>(c)));
    std::string unique = name + "_" + suffix;
    for (int k = 1; !m_names.insert(unique).second; ++k)
        unique = name + "_" + suffix + std::to_string(k);
    note(TranslationNoteKind::Renamed, where, element, name,
         "named '" + unique + "' in the handexo model (a handexo model names each component once)");
    return unique;
}

std::string ImportContext::wrapObjectName(const std::string& name) const {
    const auto it = m_wrapObjects.find(name);
    return it == m_wrapObjects.end() ? "" : it->second;
}

void ImportContext::setWrapObjectName(const std::string& osim, const std::string& handexo) {
    m_wrapObjects[osim] = handexo;
}

void ImportContext::leftOut(const SourceLocation& where, const std::string& element,
                            const std::string& name, const std::string& what) {
    note(TranslationNoteKind::LeftOut, where, element, name, what);
}

void ImportContext::displayOnly(const SourceLocation& where, const std::string& element,
                                const std::string& name, const std::string& what) {
    note(TranslationNoteKind::DisplayOnly, where, element, name, what);
}

void ImportContext::substituted(const SourceLocation& where, const std::string& element,
                                const std::string& name, const std::string& what) {
    note(TranslationNoteKind::Substituted, where, element, name, what);
}

void ImportContext::note(TranslationNoteKind kind, const SourceLocation& where,
                         const std::string& element, const std::string& name,
                         const std::string& what) {
    m_out.notes.push_back({kind, where, element, name, what});
}

}  // namespace handexo::osimport
