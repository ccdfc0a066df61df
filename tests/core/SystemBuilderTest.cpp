#include <gtest/gtest.h>

#include "CoreTestUtil.h"
#include "handexo/core/SystemBuilder.h"

using namespace handexo;

TEST(SystemBuilder, MapsNamesToSimbodyIndices) {
    const auto r = test::coreRegistry();
    const std::string xml = test::modelXml(
        "<Body name=\"a\" mass=\"1\" inertia=\"1 1 1 0 0 0\"/>\n"
        "<Body name=\"b\" mass=\"1\" inertia=\"1 1 1 0 0 0\"/>\n"
        "<PinJoint name=\"ja\" parent=\"ground\" child=\"a\" coordinate=\"qa\"/>\n"
        "<TwoAxisJoint name=\"jb\" parent=\"a\" child=\"b\" first_axis=\"0 0 1\" "
        "second_axis=\"1 0 0\"/>\n");
    Model m(readModelString(xml, r), r);
    const SystemBuilder& built = m.built();
    EXPECT_EQ(built.bodyIndex("ground"), SimTK::GroundIndex);
    EXPECT_TRUE(built.hasBody("a"));
    EXPECT_THROW(built.bodyIndex("c"), std::out_of_range);
    ASSERT_EQ(built.coordinates().size(), 3u);
    EXPECT_EQ(built.coordinate("jb_1").joint, "jb");
    EXPECT_EQ(built.coordinate("jb_2").body, built.bodyIndex("b"));
    // distinct q slots, all inside the state
    const SimTK::State& s = m.initialState();
    std::set<int> qs;
    for (const auto& c : built.coordinates()) qs.insert(built.qIndex(s, c.name));
    EXPECT_EQ(qs.size(), 3u);
    EXPECT_EQ(*qs.rbegin(), s.getNQ() - 1);
}

TEST(SystemBuilder, BodyFixedXYZMatchesSuccessiveRotations) {
    const SimTK::Rotation R = bodyFixedXYZ({0.1, -0.2, 0.3});
    const SimTK::Rotation expected = SimTK::Rotation(0.1, SimTK::XAxis) *
                                     SimTK::Rotation(-0.2, SimTK::YAxis) *
                                     SimTK::Rotation(0.3, SimTK::ZAxis);
    EXPECT_LT((R.asMat33() - expected.asMat33()).norm(), 1e-15);
}
