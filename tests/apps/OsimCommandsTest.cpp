// handexo import and export, and an .osim included in a model file, run as a user runs them.

#include <filesystem>

#include "CliTestSupport.h"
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
