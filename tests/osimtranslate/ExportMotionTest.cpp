// A run's states as an OpenSim motion: which columns, which units, and states of another model.

#include <gtest/gtest.h>

#include <cmath>

#include "ImportTestSupport.h"
#include "handexo/base/Diagnostics.h"
#include "handexo/base/XmlModel.h"
#include "handexo/core/Model.h"
#include "handexo/osimtranslate/ExportMotion.h"

using namespace handexo;

namespace {

// one rotational coordinate (a pin) and one translational (a slider), as the import makes them
const Model& twoJointModel() {
    static const Model model = [] {
        const std::string xml =
            "<handexo version=\"1\">\n"
            "<Body name=\"a\" mass=\"1\" inertia=\"0.01 0.01 0.01 0 0 0\"/>\n"
            "<Body name=\"b\" mass=\"1\" inertia=\"0.01 0.01 0.01 0 0 0\"/>\n"
            "<PinJoint name=\"pin\" parent=\"ground\" child=\"a\" axis=\"0 0 1\" coordinate=\"q\"/>\n"
            "<SliderJoint name=\"slide\" parent=\"a\" child=\"b\" axis=\"1 0 0\" coordinate=\"x\"/>\n"
            "</handexo>\n";
        return Model(readModelString(xml, test::importRegistry(), "two.xml"), test::importRegistry());
    }();
    return model;
}

Table states(const std::vector<std::string>& columns, const std::vector<std::vector<double>>& rows) {
    Table t(columns);
    for (const auto& r : rows) t.appendRow(r);
    return t;
}

}  // namespace

TEST(ExportMotion, RotationsGoOutInDegreesTranslationsInMetresWithoutTheSpeeds) {
    const Table s = states({"time", "q", "x", "q_speed", "x_speed"},
                           {{0, 0, 0, 0, 0}, {0.5, M_PI / 2, 0.25, 1, 2}, {1, -M_PI, -0.1, 3, 4}});
    const Table motion = calcOsimMotion(twoJointModel(), s, "states.csv");
    EXPECT_EQ(motion.columns(), (std::vector<std::string>{"time", "q", "x"}));
    EXPECT_TRUE(motion.inDegrees);
    ASSERT_EQ(motion.rowCount(), 3u);
    EXPECT_EQ(motion.column("time"), (std::vector<double>{0, 0.5, 1}));
    EXPECT_DOUBLE_EQ(motion.at(1, 1), 90);
    EXPECT_DOUBLE_EQ(motion.at(2, 1), -180);
    EXPECT_EQ(motion.column("x"), (std::vector<double>{0, 0.25, -0.1}));
}

TEST(ExportMotion, TheMotFileReadsBackAsOpenSimsStorageInDegrees) {
    const Table s = states({"time", "q", "x"}, {{0, 0.1, 0.2}, {0.01, 0.3, 0.4}});
    Table motion = calcOsimMotion(twoJointModel(), s, "states.csv");
    motion.name = "run";
    const std::string text = toSto(motion);
    EXPECT_EQ(text.rfind("run\nversion=1\nnRows=2\nnColumns=3\ninDegrees=yes\nendheader\n", 0), 0u)
        << text;
    const Table back = parseTable(text, "run.mot");
    EXPECT_TRUE(back.inDegrees);
    EXPECT_EQ(back.columns(), motion.columns());
    for (std::size_t c = 0; c < 3; ++c) EXPECT_EQ(back.column(c), motion.column(c));  // bit for bit
}

TEST(ExportMotion, StatesWithoutTheModelsCoordinateAreAnErrorAtTheFile) {
    const Table s = states({"time", "q"}, {{0, 0}});
    try {
        calcOsimMotion(twoJointModel(), s, "other/states.csv");
        FAIL() << "no error";
    } catch (const InputError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("other/states.csv:1"), std::string::npos) << what;
        EXPECT_NE(what.find("'x'"), std::string::npos) << what;
    }
    EXPECT_THROW(calcOsimMotion(twoJointModel(), states({"t", "q", "x"}, {{0, 0, 0}}), "s.csv"),
                 InputError);
}
