// The handexo command as a user runs it: exit codes, messages on stderr, output on stdout.

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "CliTestSupport.h"

namespace fs = std::filesystem;

namespace {

using handexo::test::CommandResult;

// runs `handexo ARGS`, capturing stdout and stderr in a folder of the test's own
CommandResult cli(const std::string& args) {
    const std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    const fs::path dir = fs::temp_directory_path() / "handexo_cli_test" / test;
    fs::create_directories(dir);
    return handexo::test::runHandexo(args, dir);
}

std::string model(const std::string& name) {
    return std::string(HANDEXO_MODELS_DIR) + "/" + name;
}

fs::path writeModel(const std::string& name, const std::string& text) {
    return handexo::test::writeTempFile("handexo_cli_test", name, text);
}

}  // namespace

TEST(Cli, ValidatePrintsTheSummary) {
    const CommandResult r = cli("validate " + model("pendulum.xml"));
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("independent degrees of freedom 1"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("bodies       1: bob"), std::string::npos) << r.out;
}

TEST(Cli, ValidateJsonIsMachineReadable) {
    const CommandResult r = cli("validate " + model("pendulum.xml") + " --json");
    ASSERT_EQ(r.code, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["mobilities"], 1);
    EXPECT_EQ(j["joints"][0]["name"], "swing");
}

TEST(Cli, BadInputExitsWithTwoAndFileLineOnStderr) {
    const fs::path bad = writeModel(
        "bad.xml", "<handexo version=\"1\">\n<Body name=\"b\" mass=\"-1\"/>\n</handexo>\n");
    const CommandResult r = cli("validate " + bad.string());
    EXPECT_EQ(r.code, 2);
    EXPECT_EQ(r.err, bad.string() +
                         ":2: error: Body 'b': mass must be 0 or in [1e-09, 10000] kg (got -1)\n");
    EXPECT_EQ(r.out, "");
    const CommandResult missing = cli("validate /nonexistent.xml");
    EXPECT_EQ(missing.code, 2);
    EXPECT_NE(missing.err.find("model file '/nonexistent.xml' cannot be opened"),
              std::string::npos);
}

TEST(Cli, UsageErrorsExitWithTwo) {
    EXPECT_EQ(cli("").code, 2);
    EXPECT_EQ(cli("frobnicate").code, 2);
    EXPECT_EQ(cli("validate").code, 2);
    EXPECT_EQ(cli("validate --help").code, 0);
}

TEST(Cli, SchemaListsAttributesWithUnitsAndDefaults) {
    const CommandResult r = cli("schema Body --json");
    ASSERT_EQ(r.code, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    const auto& mass = j["Body"]["attributes"][0];
    EXPECT_EQ(mass["name"], "mass");
    EXPECT_EQ(mass["unit"], "kg");
    EXPECT_EQ(mass["required"], true);
    EXPECT_EQ(mass["bounds"], "0 or in [1e-09, 10000] kg");
    EXPECT_EQ(j["Body"]["attributes"][1]["bounds"], "each in [-100, 100] m");  // center_of_mass
    const CommandResult text = cli("schema");
    EXPECT_EQ(text.code, 0);
    EXPECT_NE(text.out.find("<PinJoint>"), std::string::npos);
    const CommandResult unknown = cli("schema Bdy");
    EXPECT_EQ(unknown.code, 2);
    EXPECT_NE(unknown.err.find("did you mean 'Body'?"), std::string::npos) << unknown.err;
}

TEST(Cli, RunWritesTheTableTwiceAndTheSummary) {
    const fs::path out = fs::temp_directory_path() / "handexo_cli_test" / "run";
    fs::remove_all(out);
    const CommandResult r = cli("run " + model("studies/paper_passive.xml") + " --out " +
                                out.string() + " --set study.duration=0.05 --quiet");
    ASSERT_EQ(r.code, 0) << r.err;
    std::ifstream csv(out / "timeseries.csv"), sto(out / "timeseries.sto");
    std::string csvHeader, stoLine, stoHeader;
    std::getline(csv, csvHeader);
    while (std::getline(sto, stoLine) && stoLine != "endheader") {
    }
    std::getline(sto, stoHeader);
    for (char& c : stoHeader)
        if (c == '\t') c = ',';
    EXPECT_EQ(csvHeader, stoHeader);
    EXPECT_EQ(csvHeader.rfind("time,mcp_flexion,mcp_flexion_speed,motor_angle,", 0), 0u)
        << csvHeader;
    std::stringstream text;
    text << std::ifstream(out / "summary.json").rdbuf();
    const auto summary = nlohmann::json::parse(text.str());
    EXPECT_EQ(summary["frames"], 51);
    EXPECT_EQ(summary["parameters"]["study"]["duration"], 0.05);
}

TEST(Cli, RunRejectsBadSettingsWithTheirFileAndLine) {
    const CommandResult typo =
        cli("run " + model("studies/paper_passive.xml") + " --out /tmp/never --set motor.dampng=1");
    EXPECT_EQ(typo.code, 2);
    EXPECT_NE(typo.err.find("exo.xml:"), std::string::npos) << typo.err;
    EXPECT_NE(typo.err.find("Motor 'motor': has no attribute 'dampng'; did you mean 'damping'?"),
              std::string::npos)
        << typo.err;
    const CommandResult syntax =
        cli("run " + model("studies/paper_passive.xml") + " --out /tmp/never --set kp");
    EXPECT_EQ(syntax.code, 2);
    EXPECT_FALSE(fs::exists("/tmp/never/summary.json"));
}
