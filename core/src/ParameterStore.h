#pragma once
// The force element that allocates the discrete variables of every State-held attribute
// (StateParameter.h). It applies no force.

#include <deque>
#include <string>
#include <vector>

#include "handexo/core/StateParameter.h"

namespace handexo {

class ParameterStore : public SimTK::Force::Custom::Implementation {
public:
    explicit ParameterStore(const SimTK::GeneralForceSubsystem& forces) : m_forces(forces) {}

    /// Registers a parameter before the system's topology is realized.
    void add(const std::string& owner, const std::string& attribute, std::vector<double> initial);
    /// The handle of a registered parameter; std::logic_error when there is none.
    StateParameter find(const std::string& owner, const std::string& attribute) const;
    bool has(const std::string& owner, const std::string& attribute) const;

    void calcForce(const SimTK::State&, SimTK::Vector_<SimTK::SpatialVec>&,
                   SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector&) const override {}
    SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }
    void realizeTopology(SimTK::State& state) const override;

private:
    struct Entry {
        std::string owner, attribute;
        std::vector<double> initial;
        mutable SimTK::DiscreteVariableIndex index;
    };
    const Entry* findEntry(const std::string& owner, const std::string& attribute) const;
    const SimTK::GeneralForceSubsystem& m_forces;
    std::deque<Entry> m_entries;  // a deque: handles point at the indices
};

}  // namespace handexo
