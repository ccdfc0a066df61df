#pragma once
/// \file
/// A registered piece of a model (a body, a joint, a muscle, a gear train, a ring bushing, ...).
///
/// \par Life cycle
/// parse (XML -> spec, driven by the type's AttributeTable) -> validate (values the table cannot
/// check alone) -> connect (resolve the names it refers to) -> addToSystem (const: adds its
/// Simbody elements to the system once) -> initState (sets what it owns in a fresh State).
/// Everything that changes during a run lives in the SimTK::State, never in the component; so do
/// the attributes its table marks inState() (Attribute.h), which it reads from the State through
/// SystemBuilder::stateParameter. What it offers at a State it declares as outputs (Output.h).

#include <nlohmann/json_fwd.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "handexo/base/ComponentSpec.h"
#include "handexo/base/Diagnostics.h"

namespace SimTK {
class State;
}

namespace handexo {

class ConnectContext;
class SystemBuilder;
class Model;

/// The name that always refers to Simbody's ground body.
constexpr const char* kGroundName = "ground";

/// Broad role of a component, used to group them in summaries.
enum class ComponentKind { Body, Joint, Constraint, Force, Muscle, Marker, Setting };
std::string toString(ComponentKind k);

class Component {
public:
    virtual ~Component() = default;

    virtual const ComponentSpec& baseSpec() const = 0;
    virtual ComponentKind kind() const = 0;
    const std::string& name() const { return baseSpec().name; }
    std::string typeName() const { return baseSpec().typeName(); }
    const SourceLocation& location() const { return baseSpec().where; }

    /// Checks of values that bounds alone cannot express (e.g. a positive-definite inertia).
    virtual void validate(Diagnostics& diagnostics) const {}
    /// Resolves the names this component refers to; reports dangling references.
    virtual void connect(ConnectContext& context) {}
    /// Bodies that must exist in the system before addToSystem (e.g. a joint's parent).
    virtual std::vector<std::string> requiredBodies() const { return {}; }
    /// Components whose addToSystem must run before this one's (e.g. a controller's motor).
    virtual std::vector<std::string> requiredComponents() const { return {}; }
    /// Bodies that addToSystem creates (e.g. a joint's child).
    virtual std::vector<std::string> providedBodies() const { return {}; }
    /// Generalized coordinates that addToSystem creates, by name (a joint's).
    virtual std::vector<std::string> providedCoordinates() const { return {}; }
    /// Called on every component before any addToSystem, for what changes how other components
    /// are built (a reduced gear train declares the joints it builds itself as followers).
    virtual void prepare(SystemBuilder& builder) const {}
    /// Adds this component's Simbody elements. Called once, in an order that honours
    /// requiredBodies/providedBodies.
    virtual void addToSystem(SystemBuilder& builder) const = 0;
    /// Sets this component's part of a fresh State (realized to Topology).
    virtual void initState(const Model& model, SimTK::State& state) const {}
    /// Adds this component's inspection data at `state` (realized to Velocity) to `out`.
    virtual void describe(const Model& model, const SimTK::State& state,
                          nlohmann::json& out) const {}
    /// Adds model-level keys to the whole summary (e.g. a device's independent DOFs).
    virtual void summarize(const Model& model, const SimTK::State& state,
                           nlohmann::json& summary) const {}

    /// Reports a problem attributed to this component at its file:line.
    void error(Diagnostics& diagnostics, const std::string& message) const;
};

/// Holds a copy of its spec; most components derive from this. `Base` is Component or an
/// interface derived from it (a Muscle).
template <class Spec, class Base = Component>
class ComponentOf : public Base {
public:
    explicit ComponentOf(Spec spec) : m_spec(std::move(spec)) {}
    const ComponentSpec& baseSpec() const override { return m_spec; }
    const Spec& spec() const { return m_spec; }

private:
    Spec m_spec;
};

/// Base of components that only carry settings for a study (no Simbody elements): their kind is
/// Setting and addToSystem adds nothing.
template <class Spec>
class SettingOf : public ComponentOf<Spec> {
public:
    using ComponentOf<Spec>::ComponentOf;
    ComponentKind kind() const override { return ComponentKind::Setting; }
    void addToSystem(SystemBuilder&) const override {}
};

/// What connect() may look up: the other components of the model, by name.
class ConnectContext {
public:
    ConnectContext(const std::vector<const Component*>& components, Diagnostics& diagnostics);

    Diagnostics& diagnostics() { return m_diagnostics; }
    const std::vector<const Component*>& components() const { return m_components; }
    /// The component called `name`, or nullptr.
    const Component* find(const std::string& name) const;

    /// Resolves reference attribute `attribute` of `from` naming a component of type T; reports
    /// "ATTRIBUTE 'NAME' names no KIND (did you mean ...)" and returns nullptr when it fails.
    template <class T>
    const T* require(const Component& from, const std::string& attribute, const std::string& name,
                     const std::string& kind) {
        const Component* c = find(name);
        if (auto typed = dynamic_cast<const T*>(c)) return typed;
        reportDangling(from, attribute, name, kind, c != nullptr);
        return nullptr;
    }
    /// The component (a joint) that creates coordinate `coordinate`, or nullptr.
    const Component* findJointOfCoordinate(const std::string& coordinate) const;
    /// True when `name` is "ground" or a component of kind Body; reports otherwise.
    bool requireBody(const Component& from, const std::string& attribute, const std::string& name);

private:
    void reportDangling(const Component& from, const std::string& attribute,
                        const std::string& name, const std::string& kind, bool existsOtherKind);

    const std::vector<const Component*>& m_components;
    Diagnostics& m_diagnostics;
};

}  // namespace handexo
