// handexo sweep and merge as a user runs them: resume after a kill, shards merged.

#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <map>
#include <nlohmann/json.hpp>
#include <thread>

#include "CliTestSupport.h"

using namespace handexo::test;
namespace fs = std::filesystem;

namespace {

// eight short cases of the admittance study
fs::path writeSweep(const fs::path& dir, double duration) {
    const fs::path file = dir / "sweep.xml";
    std::ofstream(file) << "<handexo version=\"1\">\n<Sweep name=\"cli\" study=\""
                        << modelFile("studies/paper_admittance.xml") << "\">\n"
                        << "<Set parameter=\"study.duration\" value=\"" << duration << "\"/>\n"
                        << "<Axis parameter=\"controller.kp\" values=\"0.5 1 1.5 2\"/>\n"
                        << "<Axis parameter=\"controller.m\" values=\"0.01 0.1\"/>\n"
                        << "</Sweep>\n</handexo>\n";
    return file;
}

int countFiles(const fs::path& cases, const std::string& name) {
    int n = 0;
    if (!fs::exists(cases)) return 0;
    for (const auto& c : fs::directory_iterator(cases)) n += fs::exists(c.path() / name);
    return n;
}

}  // namespace

TEST(SweepCommand, KilledAndRestartedLosesNothingAndRepeatsNothing) {
    const fs::path dir = testScratch("handexo_sweep_cli");
    const fs::path sweep = writeSweep(dir, 0.4);
    const fs::path out = dir / "out";
    // start a one-worker sweep and kill it (SIGKILL: no clean-up) once two cases are done
    const pid_t pid = fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
        const std::string exe = HANDEXO_EXE;
        execl(exe.c_str(), exe.c_str(), "sweep", sweep.c_str(), "--out", out.c_str(), "--jobs", "1",
              "--quiet", static_cast<char*>(nullptr));
        _exit(127);
    }
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (countFiles(out / "cases", "summary.json") < 2 &&
           std::chrono::steady_clock::now() < deadline)
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    kill(pid, SIGKILL);
    int status = 0;
    waitpid(pid, &status, 0);
    const int before = countFiles(out / "cases", "summary.json");
    ASSERT_GE(before, 2);
    ASSERT_LT(before, 8) << "the sweep finished before it could be killed";
    std::map<fs::path, fs::file_time_type> stamps;  // of the cases done before the kill
    for (const auto& c : fs::directory_iterator(out / "cases"))
        if (fs::exists(c.path() / "summary.json"))
            stamps[c.path()] = fs::last_write_time(c.path() / "summary.json");

    const CommandResult again =
        runHandexo("sweep " + sweep.string() + " --out " + out.string() + " --jobs 2", dir);
    ASSERT_EQ(again.code, 0) << again.err;
    EXPECT_NE(again.err.find(std::to_string(before) + " from before"), std::string::npos)
        << again.err;
    EXPECT_EQ(countFiles(out / "cases", "summary.json"), 8);
    for (const auto& [folder, stamp] : stamps)  // not run again
        EXPECT_EQ(fs::last_write_time(folder / "summary.json"), stamp) << folder;
    // and the result is the uninterrupted sweep's
    const CommandResult clean = runHandexo(
        "sweep " + sweep.string() + " --out " + (dir / "clean").string() + " --quiet", dir);
    ASSERT_EQ(clean.code, 0) << clean.err;
    EXPECT_EQ(withoutTimes(readText(out / "summary.csv")),
              withoutTimes(readText(dir / "clean/summary.csv")));
}

TEST(SweepCommand, ShardsMergeIntoTheSingleMachineSummary) {
    const fs::path dir = testScratch("handexo_sweep_cli");
    const fs::path sweep = writeSweep(dir, 0.05);
    std::string shards;
    for (int k = 1; k <= 3; ++k) {
        const std::string shard = (dir / ("shard" + std::to_string(k))).string();
        const CommandResult r = runHandexo("sweep " + sweep.string() + " --out " + shard +
                                               " --shard " + std::to_string(k) + "/3 --quiet",
                                           dir);
        ASSERT_EQ(r.code, 0) << r.err;
        shards += " " + shard;
    }
    // a shard missing is refused, and nothing is written
    const CommandResult partial = runHandexo(
        "merge " + (dir / "shard1").string() + " --out " + (dir / "partial").string(), dir);
    EXPECT_EQ(partial.code, 2);
    EXPECT_NE(partial.err.find("cases are in none of the folders"), std::string::npos)
        << partial.err;
    EXPECT_FALSE(fs::exists(dir / "partial/summary.csv"));

    const CommandResult merged =
        runHandexo("merge" + shards + " --out " + (dir / "merged").string(), dir);
    ASSERT_EQ(merged.code, 0) << merged.err;
    const CommandResult whole = runHandexo(
        "sweep " + sweep.string() + " --out " + (dir / "whole").string() + " --quiet", dir);
    ASSERT_EQ(whole.code, 0) << whole.err;
    EXPECT_EQ(withoutTimes(readText(dir / "merged/summary.csv")),
              withoutTimes(readText(dir / "whole/summary.csv")));
}

TEST(SweepCommand, BadInputExitsWithTwo) {
    const fs::path dir = testScratch("handexo_sweep_cli");
    const fs::path sweep = writeSweep(dir, 0.05);
    const CommandResult shard = runHandexo(
        "sweep " + sweep.string() + " --out " + (dir / "o").string() + " --shard 4/3", dir);
    EXPECT_EQ(shard.code, 2);
    EXPECT_NE(shard.err.find("--shard '4/3': expected K/N with 1 <= K <= N"), std::string::npos)
        << shard.err;
    std::ofstream(dir / "typo.xml") << "<handexo version=\"1\">\n<Sweep name=\"t\" study=\""
                                    << modelFile("studies/paper_admittance.xml")
                                    << "\">\n<Axis parameter=\"controller.mass\" values=\"1\"/>\n"
                                       "</Sweep>\n</handexo>\n";
    const CommandResult typo =
        runHandexo("sweep " + (dir / "typo.xml").string() + " --out " + (dir / "o2").string(), dir);
    EXPECT_EQ(typo.code, 2);
    EXPECT_NE(typo.err.find("AdmittanceController has no attribute 'mass'"), std::string::npos)
        << typo.err;
    EXPECT_FALSE(fs::exists(dir / "o2"));
}

TEST(SweepCommand, ACaseIsWhatHandexoRunGivesWithItsSettings) {
    const fs::path dir = testScratch("handexo_sweep_cli");
    const fs::path sweep = writeSweep(dir, 0.1);
    const CommandResult s =
        runHandexo("sweep " + sweep.string() + " --out " + (dir / "s").string() + " --quiet", dir);
    ASSERT_EQ(s.code, 0) << s.err;
    const CommandResult r = runHandexo(
        "run " + modelFile("studies/paper_admittance.xml") + " --out " + (dir / "r").string() +
            " --set study.duration=0.1 --set controller.kp=1.5 --set controller.m=0.1 --quiet",
        dir);
    ASSERT_EQ(r.code, 0) << r.err;
    const fs::path sweepCase = dir / "s/cases/controller.kp=1.5,controller.m=0.1";
    EXPECT_TRUE(readText(sweepCase / "timeseries.csv") == readText(dir / "r/timeseries.csv"));
    auto summary = [](const fs::path& p) {
        auto j = nlohmann::json::parse(readText(p / "summary.json"));
        j.erase("wall_time_s");
        j.erase("timing");
        return j;
    };
    EXPECT_EQ(summary(sweepCase), summary(dir / "r"));
}

namespace {
// a tmpfs of `size` at `dir` (root only); "" when mounted, else why not
std::string mountTmpfs(const fs::path& dir, const std::string& size) {
    fs::create_directories(dir);
    const std::string command = "mount -t tmpfs -o size=" + size + " tmpfs '" + dir.string() +
                                "' 2>" + (dir.parent_path() / "mount.err").string();
    if (std::system(command.c_str()) == 0) return "";
    const std::string why = readText(dir.parent_path() / "mount.err");
    return why.empty() ? "mount failed" : why;
}
}  // namespace

TEST(SweepCommand, AFullDiskIsRetriedOnTheNextRunNotRecordedAsAFailure) {
    const fs::path dir = testScratch("handexo_sweep_full");
    const fs::path disk = dir / "disk";
    const std::string why = mountTmpfs(disk, "600k");
    if (!why.empty()) GTEST_SKIP() << "cannot mount a small tmpfs here (" << why << ")";
    struct Unmount {
        fs::path at;
        ~Unmount() { std::system(("umount '" + at.string() + "'").c_str()); }
    } unmount{disk};
    // eight cases of ~130 KB each do not fit in 600 KB
    const fs::path sweep = writeSweep(dir, 0.1);
    const fs::path out = disk / "out";
    const CommandResult full =
        runHandexo("sweep " + sweep.string() + " --out " + out.string() + " --jobs 2 --quiet", dir);
    EXPECT_EQ(full.code, 1) << full.err;
    EXPECT_NE(full.err.find("No space left on device"), std::string::npos) << full.err;
    EXPECT_NE(full.err.find("cannot write '" + out.string()), std::string::npos) << full.err;
    EXPECT_EQ(full.err.find("internal error"), std::string::npos) << full.err;
    const int written = countFiles(out / "cases", "summary.json");
    EXPECT_LT(written, 8);
    // no case records the full disk as its own failure
    for (const auto& c : fs::directory_iterator(out / "cases")) {
        if (!fs::exists(c.path() / "failed.json")) continue;
        const auto failed = nlohmann::json::parse(readText(c.path() / "failed.json"));
        EXPECT_TRUE(failed.value("io", false)) << c.path();
    }
    // space freed: the next run runs the rest, repeats nothing and succeeds
    ASSERT_EQ(std::system(("mount -o remount,size=64m '" + disk.string() + "'").c_str()), 0);
    const CommandResult again =
        runHandexo("sweep " + sweep.string() + " --out " + out.string() + " --jobs 2", dir);
    ASSERT_EQ(again.code, 0) << again.err;
    EXPECT_NE(again.err.find(std::to_string(written) + " from before"), std::string::npos)
        << again.err;
    EXPECT_EQ(countFiles(out / "cases", "summary.json"), 8);
    const std::string csv = readText(out / "summary.csv");
    int done = 0;
    for (std::size_t at = csv.find(",done,"); at != std::string::npos;
         at = csv.find(",done,", at + 1))
        ++done;
    EXPECT_EQ(done, 8) << csv;
}
