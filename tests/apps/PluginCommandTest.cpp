// handexo --plugin and HANDEXO_PLUGINS: a plugin's types reach every command; a plugin of
// another version, a file that is no plugin and a missing file are refused with exit 2.

#include <gtest/gtest.h>

#include "CliTestSupport.h"
#include "handexo/base/Version.h"

using namespace handexo::test;

namespace {

CommandResult cli(const std::string& args) {
    return runHandexo(args, testScratch("plugin_cli"));
}

}  // namespace

TEST(PluginCommand, SchemaListsAPluginsTypeWithItsAttributes) {
    const CommandResult all = cli(std::string("--plugin ") + HANDEXO_TEST_PLUGIN + " schema");
    ASSERT_EQ(all.code, 0) << all.err;
    EXPECT_NE(all.out.find("PluginProbe"), std::string::npos);
    const CommandResult one =
        cli(std::string("--plugin ") + HANDEXO_TEST_PLUGIN + " schema PluginProbe --json");
    ASSERT_EQ(one.code, 0) << one.err;
    EXPECT_NE(one.out.find("\"gain\""), std::string::npos) << one.out;
    // without the plugin the type is unknown
    EXPECT_EQ(cli("schema PluginProbe").code, 2);
}

TEST(PluginCommand, TheEnvironmentListLoadsPluginsToo) {
    // empty entries of the colon-separated list are skipped
    const auto dir = testScratch("plugin_env");
    const std::string command = std::string("HANDEXO_PLUGINS=:") + HANDEXO_TEST_PLUGIN + ": " +
                                HANDEXO_EXE + " schema PluginProbe >" + (dir / "out").string() +
                                " 2>&1";
    EXPECT_EQ(std::system(command.c_str()), 0) << readText(dir / "out");
    EXPECT_NE(readText(dir / "out").find("gain"), std::string::npos);
}

TEST(PluginCommand, APluginOfAnotherVersionIsRefusedNamingBothVersions) {
    const CommandResult r =
        cli(std::string("--plugin ") + HANDEXO_WRONG_VERSION_PLUGIN + " schema");
    EXPECT_EQ(r.code, 2) << r.err;  // not the abort() of its registration function
    EXPECT_NE(r.err.find("built against handexo 0.0.0-other"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(std::string("this is handexo ") + HANDEXO_VERSION_STRING),
              std::string::npos)
        << r.err;
    EXPECT_NE(r.err.find(HANDEXO_WRONG_VERSION_PLUGIN), std::string::npos) << r.err;
}

TEST(PluginCommand, AFileThatIsNoPluginIsRefused) {
    const CommandResult missing = cli("--plugin /nonexistent/libnothing.so schema");
    EXPECT_EQ(missing.code, 2);
    EXPECT_NE(missing.err.find("cannot be loaded"), std::string::npos) << missing.err;
    // a shared library without the entry points
    const CommandResult noEntry = cli("--plugin libc.so.6 schema");
    EXPECT_EQ(noEntry.code, 2);
    EXPECT_NE(noEntry.err.find("has no entry point handexo_plugin_version"), std::string::npos)
        << noEntry.err;
}

TEST(PluginCommand, APluginCannotRegisterATypeThatExists) {
    // loading the same plugin twice registers PluginProbe twice
    const CommandResult r = cli(std::string("--plugin ") + HANDEXO_TEST_PLUGIN + " --plugin " +
                                HANDEXO_TEST_PLUGIN + " schema");
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("registered twice"), std::string::npos) << r.err;
}
