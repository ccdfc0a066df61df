#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "CoreTestUtil.h"
#include "handexo/core/ModelSummary.h"

using namespace handexo;

TEST(ModelSummary, CountsMobilitiesAndIndependentDofsOfThePendulum) {
    const auto r = test::coreRegistry();
    Model m(readModelFile(std::string(HANDEXO_MODELS_DIR) + "/pendulum.xml", r), r);
    const nlohmann::json s = summarizeModel(m);
    EXPECT_EQ(s["mobilities"], 1);
    EXPECT_EQ(s["independent_dofs"], 1);
    EXPECT_EQ(s["constraint_equations"], 0);
    ASSERT_EQ(s["bodies"].size(), 1u);
    EXPECT_EQ(s["bodies"][0]["name"], "bob");
    EXPECT_EQ(s["joints"][0]["type"], "PinJoint");
    EXPECT_NEAR(s["coordinates"][0]["value"].get<double>(), M_PI / 6, 1e-15);
    EXPECT_EQ(s["forces"][0]["name"], "gravity");
    const std::string text = formatSummary(s);
    EXPECT_NE(text.find("independent degrees of freedom 1"), std::string::npos) << text;
}
