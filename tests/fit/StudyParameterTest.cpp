#include <gtest/gtest.h>

#include <cmath>

#include "TestSupport.h"
#include "handexo/base/PhysicalLimits.h"
#include "handexo/base/Registry.h"
#include "handexo/base/XmlModel.h"
#include "handexo/core/Model.h"
#include "handexo/fit/StudyParameter.h"
#include "handexo/types/AllTypes.h"

namespace handexo {
namespace {

const Registry& types() {
    static const Registry r = allTypes();
    return r;
}

const ModelSpec& passive() {
    static const ModelSpec s =
        readModelFile(std::string(HANDEXO_MODELS_DIR) + "/studies/paper_passive.xml", types());
    return s;
}

TEST(StudyParameter, ReadsRangesFromTheAttributeTableOrTheText) {
    const StudyParameter d = parseStudyParameter("motor.damping", types(), passive(), "--fit");
    EXPECT_EQ(d.name(), "motor.damping");
    EXPECT_EQ(d.lower, 0);
    EXPECT_EQ(d.upper, limits::kRotationalDamping);  // the table's bounds: physical limits
    EXPECT_DOUBLE_EQ(d.valueIn(types(), passive()), 0.1066);
    const StudyParameter kp =
        parseStudyParameter("motor.damping:0.01..1:log", types(), passive(), "--vary");
    EXPECT_EQ(kp.lower, 0.01);
    EXPECT_EQ(kp.upper, 1);
    EXPECT_TRUE(kp.log);
    // degrees: value and range in degrees
    const StudyParameter a =
        parseStudyParameter("mcp_motion.amplitude_deg:1..60", types(), passive(), "--fit");
    EXPECT_NEAR(a.valueIn(types(), passive()), 25, 1e-12);
    // an element of a vector
    const StudyParameter x =
        parseStudyParameter("index_ring.ring_location.x", types(), passive(), "--fit");
    EXPECT_EQ(x.element, 0);
    EXPECT_EQ(x.name(), "index_ring.ring_location.x");
    EXPECT_DOUBLE_EQ(x.valueIn(types(), passive()), 0.05801);
}

TEST(StudyParameter, SettingsMergeElementsAndReadBackExactly) {
    const auto ps =
        parseStudyParameters("index_ring.ring_location.z,motor.damping,index_ring.ring_location.x",
                             types(), passive(), "--fit");
    const auto settings = parameterSettings(ps, {-0.006, 0.1 / 3, 0.06}, types(), passive());
    ASSERT_EQ(settings.size(), 2u);
    // the vector where its first element is named, the other element kept
    EXPECT_EQ(settings[0].text(), "index_ring.ring_location=0.06 0.01006 -0.006");
    EXPECT_EQ(settings[1].text(), "motor.damping=0.03333333333333333");
    ModelSpec edited = passive();
    for (const auto& s : settings) applyStudyEdit(types(), edited, s, "test");
    EXPECT_EQ(ps[1].valueIn(types(), edited), 0.1 / 3);
    EXPECT_EQ(ps[2].valueIn(types(), edited), 0.06);
}

TEST(StudyParameter, ErrorsNameTheParameterAndWhatIsExpected) {
    auto error = [](const std::string& text) {
        return test::inputErrorOf([&] { parseStudyParameter(text, types(), passive(), "--fit"); });
    };
    EXPECT_EQ(
        error("motr.damping"),
        "error: --fit 'motr.damping': the study has no component 'motr'; did you mean 'motor'?");
    EXPECT_EQ(error("motor.dampin"),
              "error: --fit 'motor.dampin': Motor 'motor' has no attribute 'dampin'; did you mean "
              "'damping'?");
    EXPECT_EQ(
        error("index_ring.ring_location"),
        "error: --fit 'index_ring.ring_location': ring_location holds three numbers: name one as "
        "ring_location.x, .y or .z");
    EXPECT_EQ(error("motor.damping:-1..1"),
              "error: --fit 'motor.damping:-1..1': range '-1..1' leaves the attribute's bounds (in "
              "[0, 10000] N*m*s/rad)");
    EXPECT_EQ(error("motor.damping:1..0.5"),
              "error: --fit 'motor.damping:1..0.5': range '1..0.5': lo must be below hi");
    EXPECT_EQ(error("motor.damping:log"),
              "error: --fit 'motor.damping:log': range 'log': expected lo..hi (two numbers)");
    EXPECT_EQ(
        error("mcp_motion.shape"),
        "error: --fit 'mcp_motion.shape': shape is text; a parameter must be a real number or an "
        "element of three");
    EXPECT_EQ(test::inputErrorOf([] {
                  parseStudyParameters("motor.damping,motor.damping", types(), passive(), "--fit");
              }),
              "error: --fit: 'motor.damping' is named twice");
}

}  // namespace
}  // namespace handexo
