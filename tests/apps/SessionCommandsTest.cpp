// handexo process, synth-session and compare as a user runs them: the shipped session, files
// given directly, bad input (exit 2, FILE:LINE on stderr, nothing written), and compare.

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

fs::path scratch() {
    const std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    const fs::path dir = fs::temp_directory_path() / "handexo_session_cli_test" / test;
    fs::create_directories(dir);
    return dir;
}

CommandResult cli(const std::string& args) {
    return handexo::test::runHandexo(args, scratch());
}

std::string shipped(const std::string& file) {
    return std::string(HANDEXO_MODELS_DIR) + "/sessions/passive_40bpm/" + file;
}

nlohmann::json readJson(const fs::path& p) {
    std::ifstream in(p);
    return nlohmann::json::parse(in);
}

}  // namespace

TEST(SessionCommands, ProcessTheShippedSession) {
    const fs::path out = scratch() / "processed";
    const CommandResult r = cli("process --out " + out.string());
    ASSERT_EQ(r.code, 0) << r.err;
    for (const char* f : {"cycles.csv", "cycles.sto", "signals.csv", "session_summary.json",
                          "fig4_motor.gp", "fig5_force.gp", "fig6_emg.gp"})
        EXPECT_TRUE(fs::exists(out / f)) << f;
    const auto j = readJson(out / "session_summary.json");
    EXPECT_EQ(j["cycles"]["kept"], 3);
    EXPECT_NEAR(j["range_of_motion_deg"].get<double>(), 13.78, 0.1);
    EXPECT_NE(r.err.find("cycles kept 3"), std::string::npos) << r.err;
}

TEST(SessionCommands, ProcessFilesGivenDirectlyWithMappedColumns) {
    // the shipped device file with renamed columns, as a lab's export might name them
    const fs::path dir = scratch();
    std::ifstream in(shipped("device.csv"));
    std::string header, rest;
    std::getline(in, header);
    std::stringstream body;
    body << in.rdbuf();
    std::ofstream(dir / "dev.csv") << "t,enc,Fx,Fy,Fz\n" << body.str();
    const CommandResult r =
        cli("process --device " + (dir / "dev.csv").string() + " --emg " + shipped("emg.csv") +
            " --column time=t --column motor_position=enc --column force_x=Fx --column force_y=Fy "
            "--column force_z=Fz --position-unit ticks --emg-channels 'FDI EDC' --set "
            "processing.rms_window=40 --out " +
            (dir / "out").string() + " --quiet");
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(r.err, "");
    const auto j = readJson(dir / "out" / "session_summary.json");
    EXPECT_EQ(j["emg_channels"], (nlohmann::json{"FDI", "EDC"}));
    EXPECT_NEAR(j["range_of_motion_deg"].get<double>(), 13.78, 0.1);
}

TEST(SessionCommands, BadInputExitsWithTwoAndWritesNothing) {
    const fs::path dir = scratch();
    std::ofstream(dir / "bad.csv") << "time,motor_position,force_x,force_y,force_z\n"
                                   << "0,1,0,0,0\n0.1,1,0,0,0\n0.05,1,0,0,0\n";
    const fs::path out = dir / "out";
    fs::remove_all(out);
    const CommandResult r =
        cli("process --device " + (dir / "bad.csv").string() + " --out " + out.string());
    EXPECT_EQ(r.code, 2);
    EXPECT_EQ(r.err, (dir / "bad.csv").string() +
                         ":4: error: column 'time' goes from 0.1 to 0.05 s; expected strictly "
                         "increasing time\n");
    EXPECT_FALSE(fs::exists(out));

    const CommandResult unknown = cli("process --set processing.cutof=3 --out " + out.string());
    EXPECT_EQ(unknown.code, 2);
    EXPECT_NE(unknown.err.find("has no attribute 'cutof'"), std::string::npos) << unknown.err;
    const CommandResult role = cli("process --column speed=x --out " + out.string());
    EXPECT_EQ(role.code, 2);
    EXPECT_NE(role.err.find("--column 'speed=x': expected ROLE=NAME"), std::string::npos);
    EXPECT_FALSE(fs::exists(out));
}

TEST(SessionCommands, SchemaDocumentsTheSessionFile) {
    const CommandResult r = cli("schema Processing");
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("position_cutoff"), std::string::npos);
    EXPECT_NE(r.out.find("default 8"), std::string::npos);
    EXPECT_NE(cli("schema Session").out.find("extension_at"), std::string::npos);
}

TEST(SessionCommands, SynthesizeFromARunThenProcessAndCompare) {
    const fs::path dir = scratch();
    // sample the shipped simulation again, as .mat with radians, another seed
    const CommandResult synth = cli("synth-session --sim " + shipped("simulation.csv") +
                                    " --format mat --position-unit rad --seed 3 --quiet --out " +
                                    (dir / "session").string());
    ASSERT_EQ(synth.code, 0) << synth.err;
    for (const char* f :
         {"device.mat", "emg.mat", "session.xml", "synthesis.json", "simulation.csv"})
        EXPECT_TRUE(fs::exists(dir / "session" / f)) << f;
    EXPECT_EQ(readJson(dir / "session" / "synthesis.json")["seed"], 3);

    const CommandResult processed = cli("process " + (dir / "session" / "session.xml").string() +
                                        " --quiet --out " + (dir / "processed").string());
    ASSERT_EQ(processed.code, 0) << processed.err;
    const CommandResult compare =
        cli("compare --sim " + (dir / "session" / "simulation.csv").string() + " --session " +
            (dir / "processed").string());
    ASSERT_EQ(compare.code, 0) << compare.err;
    EXPECT_NE(compare.out.find("motor_angle"), std::string::npos) << compare.out;
    const auto j = readJson(dir / "processed" / "compare.json");
    // sampled and processed, the measurement stays within 0.2 deg and 0.05 N of its simulation
    EXPECT_LT(j["signals"]["motor_angle"]["rms_difference"].get<double>(), 0.2);
    EXPECT_LT(std::abs(j["signals"]["force_z"]["peak_difference"].get<double>()), 0.05);
    EXPECT_TRUE(fs::exists(dir / "processed" / "compare.csv"));

    const CommandResult missing = cli("compare --sim " + (dir / "nothing").string() +
                                      " --session " + (dir / "processed").string());
    EXPECT_EQ(missing.code, 2);
    EXPECT_NE(missing.err.find("cannot be opened: No such file or directory"), std::string::npos)
        << missing.err;
}
