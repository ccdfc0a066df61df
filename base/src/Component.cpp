#include "handexo/base/Component.h"

#include <algorithm>

namespace handexo {

std::string toString(ComponentKind k) {
    switch (k) {
        case ComponentKind::Body:
            return "body";
        case ComponentKind::Joint:
            return "joint";
        case ComponentKind::Constraint:
            return "constraint";
        case ComponentKind::Force:
            return "force";
        case ComponentKind::Muscle:
            return "muscle";
        case ComponentKind::Marker:
            return "marker";
        case ComponentKind::Setting:
            return "setting";
    }
    return "?";
}

void Component::error(Diagnostics& diagnostics, const std::string& message) const {
    diagnostics.error(location(), typeName(), name(), message);
}

ConnectContext::ConnectContext(const std::vector<const Component*>& components,
                               Diagnostics& diagnostics)
    : m_components(components), m_diagnostics(diagnostics) {}

const Component* ConnectContext::find(const std::string& name) const {
    for (const Component* c : m_components)
        if (c->name() == name) return c;
    return nullptr;
}

const Component* ConnectContext::findJointOfCoordinate(const std::string& coordinate) const {
    for (const Component* c : m_components) {
        const std::vector<std::string> names = c->providedCoordinates();
        if (std::find(names.begin(), names.end(), coordinate) != names.end()) return c;
    }
    return nullptr;
}

bool ConnectContext::requireBody(const Component& from, const std::string& attribute,
                                 const std::string& name) {
    if (name == kGroundName) return true;
    const Component* c = find(name);
    if (c && c->kind() == ComponentKind::Body) return true;
    reportDangling(from, attribute, name, "Body", c != nullptr);
    return false;
}

void ConnectContext::reportDangling(const Component& from, const std::string& attribute,
                                    const std::string& name, const std::string& kind,
                                    bool existsOtherKind) {
    std::string message = attribute + " '" + name + "' names no " + kind;
    if (existsOtherKind) {
        message += " ('" + name + "' is a " + find(name)->typeName() + ")";
    } else {
        std::vector<std::string> names;
        for (const Component* c : m_components) names.push_back(c->name());
        if (kind == "Body") names.push_back(kGroundName);
        const std::string guess = closestName(name, names);
        if (!guess.empty()) message += "; did you mean '" + guess + "'?";
    }
    from.error(m_diagnostics, message);
}

}  // namespace handexo
