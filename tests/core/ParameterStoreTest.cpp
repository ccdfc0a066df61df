// State-held attributes (Attribute::inState): allocated for every component by the model,
// initialised from the spec, read and written generically.

#include <Simbody.h>
#include <gtest/gtest.h>

#include "CoreTestUtil.h"
#include "ParameterStore.h"
#include "handexo/core/SystemBuilder.h"

using namespace handexo;

TEST(ParameterStore, HoldsOneAndThreeNumberValues) {
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter(system);
    SimTK::GeneralForceSubsystem forces(system);
    auto* store = new ParameterStore(forces);
    store->add("motor", "damping", {0.25});
    store->add("ring", "stiffness", {1, 2, 3});
    EXPECT_THROW(store->add("motor", "damping", {1}), std::logic_error);
    const StateParameter damping = store->find("motor", "damping");
    const StateParameter stiffness = store->find("ring", "stiffness");
    EXPECT_THROW(store->find("motor", "mass"), std::logic_error);
    SimTK::Force::Custom(forces, store);
    SimTK::State s = system.realizeTopology();
    EXPECT_EQ(damping.getReal(s), 0.25);
    EXPECT_EQ(stiffness.getVec3(s), SimTK::Vec3(1, 2, 3));
    stiffness.setNumbers(s, {4, 5, 6});
    damping.setNumbers(s, {0.5});
    EXPECT_EQ(stiffness.getNumbers(s), (std::vector<double>{4, 5, 6}));
    EXPECT_EQ(damping.getReal(s), 0.5);
    EXPECT_THROW(damping.setNumbers(s, {1, 2}), std::invalid_argument);
}

TEST(ParameterStore, AModelKeepsNoneForAttributesNotInTheState) {
    const auto r = test::coreRegistry();
    Model m(readModelString(test::modelXml("<Body name=\"b\" mass=\"1\"/>\n"
                                           "<WeldJoint name=\"w\" parent=\"ground\" child=\"b\"/>"),
                            r),
            r);
    EXPECT_TRUE(m.stateParameterNames("b").empty());
    EXPECT_THROW(m.getStateParameter(m.initialState(), "b", "mass"), std::out_of_range);
    EXPECT_THROW(m.stateParameterNames("nobody"), std::out_of_range);
}
