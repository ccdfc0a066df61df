// handexo import and export, and an .osim included in a model file, run as a user runs them.

#include <algorithm>
#include <filesystem>

#include "CliTestSupport.h"
#include "handexo/base/Table.h"
#include "opensim/OsimFixtures.h"

namespace handexo::test {
namespace {

namespace fs = std::filesystem;

std::string write(const fs::path& dir, const std::string& name, const std::string& text) {
    std::ofstream(dir / name) << text;
    return (dir / name).string();
}

// the small model with a force handexo has no element for
std::string withActuator() {
    std::string text = kSmallModel40600;
    text.insert(text.rfind("</objects>", text.find("</ForceSet>")),
                "<CoordinateActuator name=\"drive\"><coordinate>elbow_flex</coordinate>"
                "</CoordinateActuator>\n");
    return text;
}

TEST(OsimCommands, ImportWritesAModelThatValidates) {
    const fs::path dir = testScratch("handexo_osim_commands");
    write(dir, "small.osim", kSmallModel40600);
    const CommandResult r = runHandexo("import small.osim --out small.xml", dir);
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.err.find("small.osim:"), std::string::npos) << r.err;  // Schutte's substitution
    EXPECT_EQ(runHandexo("validate small.xml", dir).code, 0);
}

TEST(OsimCommands, ImportStrictRefusesWhatIsLeftOut) {
    const fs::path dir = testScratch("handexo_osim_commands");
    write(dir, "small.osim", withActuator());
    const CommandResult strict = runHandexo("import small.osim --out small.xml --strict", dir);
    EXPECT_EQ(strict.code, 2);
    EXPECT_NE(strict.err.find("error: CoordinateActuator 'drive'"), std::string::npos)
        << strict.err;
    EXPECT_FALSE(fs::exists(dir / "small.xml"));
    const CommandResult loose = runHandexo("import small.osim --out small.xml", dir);
    EXPECT_EQ(loose.code, 0) << loose.err;
    EXPECT_NE(loose.err.find("warning: CoordinateActuator 'drive'"), std::string::npos);
}

TEST(OsimCommands, ImportOfABadFileExitsWithTwo) {
    const fs::path dir = testScratch("handexo_osim_commands");
    write(dir, "bad.osim", "<OpenSimDocument Version=\"40600\">\n<Model name=\"m\">\n<BodySet>\n");
    const CommandResult r = runHandexo("import bad.osim --out bad.xml", dir);
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("bad.osim:"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir / "bad.xml"));
}

TEST(OsimCommands, ExportListsTheExoskeletonAsLeftOutAndImportsBack) {
    const fs::path dir = testScratch("handexo_osim_commands");
    const CommandResult r =
        runHandexo("export " + modelFile("hand_exo.xml") + " --out hand_exo.osim", dir);
    ASSERT_EQ(r.code, 0) << r.err;
    for (const char* part : {"GearTrain 'gears'", "Motor 'motor'"})
        EXPECT_NE(r.err.find(part), std::string::npos) << part << "\n" << r.err;
    const CommandResult strict =
        runHandexo("export " + modelFile("hand_exo.xml") + " --out strict.osim --strict", dir);
    EXPECT_EQ(strict.code, 2);
    EXPECT_FALSE(fs::exists(dir / "strict.osim"));
    const CommandResult back = runHandexo("import hand_exo.osim --out back.xml", dir);
    EXPECT_EQ(back.code, 0) << back.err;
    EXPECT_EQ(runHandexo("validate back.xml", dir).code, 0);
}

TEST(OsimCommands, ExportWritesARunsMotionInDegreesBesideTheModel) {
    // the paper's passive run: the MCP closes 0 -> 25 deg (in the .mot, in degrees) and opens
    const fs::path dir = testScratch("handexo_osim_commands");
    const CommandResult run = runHandexo(
        "run " + modelFile("studies/paper_passive.xml") + " --out run --quiet", dir);
    ASSERT_EQ(run.code, 0) << run.err;
    const CommandResult r = runHandexo("export " + modelFile("hand_exo.xml") +
                                           " --out hand.osim --motion run/states.csv",
                                       dir);
    ASSERT_EQ(r.code, 0) << r.err;
    ASSERT_TRUE(fs::exists(dir / "hand.osim"));
    const Table motion = readTable((dir / "hand.mot").string());
    EXPECT_TRUE(motion.inDegrees);
    EXPECT_EQ(motion.columns().front(), "time");
    EXPECT_LT(motion.find("mcp_flexion_speed"), 0);
    const std::vector<double>& mcp = motion.column("mcp_flexion");
    EXPECT_NEAR(*std::max_element(mcp.begin(), mcp.end()), 25.0, 1e-6);
    EXPECT_NEAR(mcp.front(), 0.0, 1e-12);
    // states of another model: an error at the states file, and neither file written
    write(dir, "other.csv", "time,elbow\n0,0\n");
    const CommandResult bad = runHandexo("export " + modelFile("hand_exo.xml") +
                                             " --out bad.osim --motion other.csv",
                                         dir);
    EXPECT_EQ(bad.code, 2);
    EXPECT_NE(bad.err.find("other.csv:1"), std::string::npos) << bad.err;
    EXPECT_FALSE(fs::exists(dir / "bad.osim"));
    EXPECT_FALSE(fs::exists(dir / "bad.mot"));
}

TEST(OsimCommands, AModelFileIncludesAnOsim) {
    const fs::path dir = testScratch("handexo_osim_commands");
    write(dir, "arm.osim", kSmallModel40600);
    write(dir, "study.xml",
          modelXml("<include file=\"arm.osim\"/>\n"
                   "<Body name=\"cuff\" mass=\"0.1\" inertia=\"1e-5 1e-5 1e-5 0 0 0\"/>\n"
                   "<WeldJoint name=\"cuff_weld\" parent=\"lower\" child=\"cuff\"/>"));
    const CommandResult r = runHandexo("validate study.xml", dir);
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("cuff"), std::string::npos);
    EXPECT_NE(r.err.find("arm.osim:"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace handexo::test
