#include "handexo/base/ModelSpec.h"

namespace handexo {

ModelSpec::ModelSpec(const ModelSpec& other)
    : sourceFile(other.sourceFile), warnings(other.warnings) {
    for (const auto& s : other.m_specs) m_specs.push_back(s->clone());
}

ModelSpec& ModelSpec::operator=(const ModelSpec& other) {
    if (this != &other) *this = ModelSpec(other);
    return *this;
}

const ComponentSpec* ModelSpec::find(const std::string& name) const {
    for (const auto& s : m_specs)
        if (s->name == name) return s.get();
    return nullptr;
}

ComponentSpec* ModelSpec::upd(const std::string& name) {
    for (const auto& s : m_specs)
        if (s->name == name) return s.get();
    return nullptr;
}

std::vector<std::string> ModelSpec::names() const {
    std::vector<std::string> n;
    for (const auto& s : m_specs) n.push_back(s->name);
    return n;
}

}  // namespace handexo
