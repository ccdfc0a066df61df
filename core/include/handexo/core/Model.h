#pragma once
/// \file
/// A model built once from a ModelSpec: its components and the Simbody MultibodySystem they add
/// their elements to. After construction the system is topology-realized and const; every run
/// gets its own State (see initialState()).

#include <memory>
#include <string>
#include <vector>

#include "handexo/base/Component.h"
#include "handexo/base/ModelSpec.h"
#include "handexo/base/Registry.h"

namespace SimTK {
class MultibodySystem;
class SimbodyMatterSubsystem;
class State;
}  // namespace SimTK

namespace handexo {

class SystemBuilder;

class Model {
public:
    /// Validates, connects and builds. Throws InputError listing every problem found.
    Model(ModelSpec spec, const Registry& registry);
    ~Model();
    Model(const Model&) = delete;
    Model& operator=(const Model&) = delete;

    const ModelSpec& spec() const;
    const Registry& registry() const;
    const std::vector<std::unique_ptr<Component>>& components() const;
    const Component* findComponent(const std::string& name) const;
    template <class T>
    const T* findComponentAs(const std::string& name) const {
        return dynamic_cast<const T*>(findComponent(name));
    }
    template <class T>
    std::vector<const T*> componentsOf() const {
        std::vector<const T*> out;
        for (const auto& c : components())
            if (auto t = dynamic_cast<const T*>(c.get())) out.push_back(t);
        return out;
    }

    const SimTK::MultibodySystem& system() const;
    const SimTK::SimbodyMatterSubsystem& matter() const;
    /// Name -> Simbody index maps (bodies, coordinates, stations, forces, constraints).
    const SystemBuilder& built() const;

    /// The initial state: defaults set by every component, constraints projected to 1e-10,
    /// realized to Velocity. Copy it to start a run.
    const SimTK::State& initialState() const;

private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

}  // namespace handexo
