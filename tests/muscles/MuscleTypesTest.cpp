// Registration of the muscle types and the full hand model as `handexo validate` builds it.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "MuscleTestSupport.h"
#include "handexo/core/Gravity.h"
#include "handexo/core/ModelSummary.h"
#include "handexo/muscles/MuscleTypes.h"

namespace handexo {
namespace {

TEST(MuscleTypes, RegistersHillMuscleWithItsPathElements) {
    Registry r;
    registerMuscleTypes(r);
    const ComponentType& t = r.get("HillMuscle");
    EXPECT_NE(t.attributes->find("max_isometric_force"), nullptr);
    EXPECT_TRUE(t.attributes->find("pennation_angle")->acceptsDegrees());
    EXPECT_EQ(t.attributes->find("optimal_fiber_length")->unitName(), "m");
    std::vector<std::string> children;
    for (const ChildList& c : t.attributes->childLists()) children.push_back(c.tag);
    EXPECT_EQ(children, (std::vector<std::string>{"PathPoint", "ConditionalPathPoint",
                                                  "MovingPathPoint", "PathWrap"}));
    EXPECT_THROW(registerMuscleTypes(r), std::logic_error);
}

TEST(MuscleTypes, HandModelBuildsWithItsJointsAndMuscles) {
    const Registry r = test::muscleRegistry();
    const auto model = test::loadHand(r);
    const nlohmann::json summary = summarizeModel(*model);
    EXPECT_EQ(summary["mobilities"], 8);
    EXPECT_EQ(summary["independent_dofs"], 8);
    EXPECT_EQ(summary["muscles"].size(), 6u);
    std::vector<std::string> coordinates;
    for (const auto& c : summary["coordinates"])
        coordinates.push_back(c["name"].get<std::string>());
    EXPECT_EQ(coordinates, (std::vector<std::string>{"mcp_flexion", "mcp_abduction", "pip_flexion",
                                                     "dip_flexion", "cmc_flexion", "cmc_abduction",
                                                     "thumb_mcp_flexion", "thumb_ip_flexion"}));
    // gravity along the hand's -x (the gear axes, parallel to the MCP flexion axis)
    // the forces: gravity, the four damped thumb joints and their four limits
    ASSERT_EQ(summary["forces"].size(), 9u);
    const auto* g = model->spec().findAs<GravitySpec>("gravity");
    ASSERT_NE(g, nullptr);
    EXPECT_EQ(g->acceleration, (Vec3{-9.80665, 0, 0}));
}

TEST(MuscleTypes, HandFlexionMovesTheFingertipPalmar) {
    const Registry r = test::muscleRegistry();
    const auto model = test::loadHand(r);
    for (const char* joint : {"mcp_flexion", "pip_flexion", "dip_flexion"}) {
        SimTK::State s = model->initialState();
        model->system().realize(s, SimTK::Stage::Position);
        const double z0 = model->built().calcStationLocation(s, "index_tip")[2];
        test::setCoordinate(*model, s, joint, test::deg(10));
        model->system().realize(s, SimTK::Stage::Position);
        EXPECT_LT(model->built().calcStationLocation(s, "index_tip")[2], z0 - 1e-3) << joint;
    }
}

TEST(MuscleTypes, ThumbFlexionMovesTheThumbTipTowardTheIndex) {
    // positive thumb flexion carries the tip ulnarly (-x), toward the index finger
    const Registry r = test::muscleRegistry();
    const auto model = test::loadHand(r);
    for (const char* joint : {"cmc_flexion", "thumb_mcp_flexion", "thumb_ip_flexion"}) {
        SimTK::State s = model->initialState();
        model->system().realize(s, SimTK::Stage::Position);
        const double x0 = model->built().calcStationLocation(s, "thumb_tip")[0];
        test::setCoordinate(*model, s, joint, test::deg(10));
        model->system().realize(s, SimTK::Stage::Position);
        EXPECT_LT(model->built().calcStationLocation(s, "thumb_tip")[0], x0 - 1e-3) << joint;
    }
}

}  // namespace
}  // namespace handexo
