#include "handexo/core/Component.h"

#include "handexo/core/Body.h"
#include "handexo/core/PinJoint.h"
#include "handexo/core/TwoAxisJoint.h"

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
        if (auto pin = dynamic_cast<const PinJoint*>(c)) {
            if (pin->coordinateName() == coordinate) return c;
        } else if (auto two = dynamic_cast<const TwoAxisJoint*>(c)) {
            if (two->firstCoordinateName() == coordinate ||
                two->secondCoordinateName() == coordinate)
                return c;
        }
    }
    return nullptr;
}

bool ConnectContext::requireBody(const Component& from, const std::string& attribute,
                                 const std::string& name) {
    if (name == Body::kGround) return true;
    return require<Body>(from, attribute, name, "Body") != nullptr;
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
        if (kind == "Body") names.push_back(Body::kGround);
        const std::string guess = closestName(name, names);
        if (!guess.empty()) message += "; did you mean '" + guess + "'?";
    }
    from.error(m_diagnostics, message);
}

}  // namespace handexo
