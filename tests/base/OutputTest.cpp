#include <gtest/gtest.h>

#include "handexo/base/Output.h"

using namespace handexo;

TEST(Output, WidthsSuffixesAndNames) {
    EXPECT_EQ(outputWidth(OutputType::Real), 1);
    EXPECT_EQ(outputWidth(OutputType::Vec3), 3);
    EXPECT_EQ(outputWidth(OutputType::Quaternion), 4);
    EXPECT_EQ(outputSuffixes(OutputType::Quaternion),
              (std::vector<std::string>{"_w", "_x", "_y", "_z"}));
    EXPECT_EQ(toString(OutputStage::Velocity), "velocity");
    EXPECT_EQ(toString(OutputType::Vec3), "vec3");
    EXPECT_EQ(detail::fillPlaceholder("moment_arm_<coordinate>", "mcp"), "moment_arm_mcp");
    EXPECT_EQ(detail::fillPlaceholder("plain", "x"), "plain");
}

TEST(Output, TypesComeFromWhatTheFunctionReturns) {
    static_assert(detail::outputTypeOf<double>() == OutputType::Real);
    static_assert(detail::outputTypeOf<const Vec3&>() == OutputType::Vec3);
    static_assert(detail::outputTypeOf<Quaternion>() == OutputType::Quaternion);
    double out[4] = {};
    detail::storeOutput(out, Quaternion{1, 2, 3, 4});
    EXPECT_EQ(out[3], 4);
}

TEST(Output, ANameIsDeclaredOnce) {
    OutputTable t;
    auto none = [](const Component&, const Model&, const OutputInfo&) {
        return std::vector<BoundOutput>{};
    };
    t.add(OutputInfo{"angle", OutputType::Real, "rad", OutputStage::Position, "doc"}, none);
    EXPECT_THROW(t.add(OutputInfo{"angle", OutputType::Real, "", OutputStage::Time, ""}, none),
                 std::logic_error);
    EXPECT_EQ(t.entries().size(), 1u);
}
