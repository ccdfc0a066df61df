// The handexo command as a user runs it: exit codes, messages on stderr, output on stdout.

#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace fs = std::filesystem;

namespace {

struct CommandResult {
    int code = -1;
    std::string out, err;
};

// runs `handexo ARGS`, capturing stdout and stderr
CommandResult handexo(const std::string& args) {
    const fs::path dir = fs::temp_directory_path() / "handexo_cli_test";
    fs::create_directories(dir);
    // per-test files: ctest runs the tests in parallel processes
    const std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    const std::string out = (dir / (test + ".out")).string(), err = (dir / (test + ".err")).string();
    const std::string command = std::string(HANDEXO_EXE) + " " + args + " >" + out + " 2>" + err;
    CommandResult r;
    const int status = std::system(command.c_str());
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    std::stringstream o, e;
    o << std::ifstream(out).rdbuf();
    e << std::ifstream(err).rdbuf();
    r.out = o.str();
    r.err = e.str();
    return r;
}

std::string model(const std::string& name) { return std::string(HANDEXO_MODELS_DIR) + "/" + name; }

fs::path writeModel(const std::string& name, const std::string& text) {
    const fs::path p = fs::temp_directory_path() / "handexo_cli_test" / name;
    fs::create_directories(p.parent_path());
    std::ofstream(p) << text;
    return p;
}

}  // namespace

TEST(Cli, ValidatePrintsTheSummary) {
    const CommandResult r = handexo("validate " + model("pendulum.xml"));
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("independent degrees of freedom 1"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("bodies       1: bob"), std::string::npos) << r.out;
}

TEST(Cli, ValidateJsonIsMachineReadable) {
    const CommandResult r = handexo("validate " + model("pendulum.xml") + " --json");
    ASSERT_EQ(r.code, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["mobilities"], 1);
    EXPECT_EQ(j["joints"][0]["name"], "swing");
}

TEST(Cli, BadInputExitsWithTwoAndFileLineOnStderr) {
    const fs::path bad = writeModel(
        "bad.xml", "<handexo version=\"1\">\n<Body name=\"b\" mass=\"-1\"/>\n</handexo>\n");
    const CommandResult r = handexo("validate " + bad.string());
    EXPECT_EQ(r.code, 2);
    EXPECT_EQ(r.err, bad.string() + ":2: error: Body 'b': mass must be >= 0 kg (got -1)\n");
    EXPECT_EQ(r.out, "");
    const CommandResult missing = handexo("validate /nonexistent.xml");
    EXPECT_EQ(missing.code, 2);
    EXPECT_NE(missing.err.find("cannot open model file"), std::string::npos);
}

TEST(Cli, UsageErrorsExitWithTwo) {
    EXPECT_EQ(handexo("").code, 2);
    EXPECT_EQ(handexo("frobnicate").code, 2);
    EXPECT_EQ(handexo("validate").code, 2);
    EXPECT_EQ(handexo("validate --help").code, 0);
}

TEST(Cli, SchemaListsAttributesWithUnitsAndDefaults) {
    const CommandResult r = handexo("schema Body --json");
    ASSERT_EQ(r.code, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    const auto& mass = j["Body"]["attributes"][0];
    EXPECT_EQ(mass["name"], "mass");
    EXPECT_EQ(mass["unit"], "kg");
    EXPECT_EQ(mass["required"], true);
    EXPECT_EQ(mass["bounds"], ">= 0 kg");
    const CommandResult text = handexo("schema");
    EXPECT_EQ(text.code, 0);
    EXPECT_NE(text.out.find("<PinJoint>"), std::string::npos);
    const CommandResult unknown = handexo("schema Bdy");
    EXPECT_EQ(unknown.code, 2);
    EXPECT_NE(unknown.err.find("did you mean 'Body'?"), std::string::npos) << unknown.err;
}
