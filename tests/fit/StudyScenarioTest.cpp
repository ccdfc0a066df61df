#include <gtest/gtest.h>

#include "TestSupport.h"
#include "handexo/base/Registry.h"
#include "handexo/base/XmlModel.h"
#include "handexo/core/Model.h"
#include "handexo/fit/StudyScenario.h"
#include "handexo/types/AllTypes.h"

namespace handexo {
namespace {

TEST(StudyScenario, AnOverlayFileBecomesTheEditsItMakes) {
    const Registry r = allTypes();
    const std::string study = std::string(HANDEXO_MODELS_DIR) + "/studies/paper_passive.xml";
    const std::string overlay = test::writeTempFile(
        "handexo_scenario", "stiff.xml",
        test::modelXml("<set parameter=\"index_ring.stiffness\" value=\"1000 20000 20000\"/>\n"
                       "<set parameter=\"motor.damping\" value=\"0.1066\"/>\n"
                       "<set parameter=\"mcp_motion.period\" value=\"2\"/>"));
    const StudyScenario s = readScenarioFile(overlay, study, r);
    EXPECT_EQ(s.name, "stiff");
    // in the model's order; motor.damping is set to the value it has: no edit
    ASSERT_EQ(s.settings.size(), 2u);
    EXPECT_EQ(s.settings[0].text(), "index_ring.stiffness=1000 20000 20000");
    EXPECT_EQ(s.settings[1].text(), "mcp_motion.period=2");
    const std::string bad =
        test::writeTempFile("handexo_scenario", "bad.xml",
                            test::modelXml("<set parameter=\"motor.damping\" value=\"-1\"/>"));
    EXPECT_NE(test::inputErrorOf([&] {
                  readScenarioFile(bad, study, r);
              }).find(bad + ":2: error: Motor 'motor'"),
              std::string::npos);
}

TEST(StudyScenario, ListsAndTheirCombinations) {
    const auto periods = acrossScenarios("mcp_motion.period+study.duration:1, 1.5,2", "--across");
    ASSERT_EQ(periods.size(), 3u);
    EXPECT_EQ(periods[1].name, "mcp_motion.period=1.5,study.duration=1.5");
    ASSERT_EQ(periods[1].settings.size(), 2u);
    EXPECT_EQ(periods[1].settings[1].text(), "study.duration=1.5");
    const auto rings =
        acrossScenarios("index_ring.stiffness:250 5000 5000,1000 20000 20000", "--across");
    EXPECT_EQ(rings[0].settings[0].value, "250 5000 5000");
    const auto all = combineScenarios({periods, {}, rings});
    ASSERT_EQ(all.size(), 6u);
    EXPECT_EQ(all[5].name,
              "mcp_motion.period=2,study.duration=2, index_ring.stiffness=1000 20000 20000");
    EXPECT_EQ(all[5].settings.size(), 3u);
    EXPECT_EQ(combineScenarios({}).front().name, "nominal");
    EXPECT_EQ(test::inputErrorOf([] { acrossScenarios("controller.kp", "--across"); }),
              "error: --across 'controller.kp': expected PARAMETER:v1,v2,...");
}

}  // namespace
}  // namespace handexo
