// Issue 14's list, case by case, as a user meets it: values that parse but make no physical
// sense and mutated files end in exit code 2 with FILE:LINE (or, for a run that diverges, exit 3
// with `unstable` or `timeout` in its summary.json), each within seconds (`timeout 30` would
// turn a hang into exit 124).

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "CliTestSupport.h"

namespace fs = std::filesystem;
using handexo::test::CommandResult;
using handexo::test::modelFile;

namespace {

struct Case {
    CommandResult result;
    fs::path dir;
};

// `handexo ARGS` under a 30 s timeout, in a folder of the test's own
Case runCli(const std::string& args) {
    Case c;
    c.dir = handexo::test::testScratch("handexo_adversarial");
    c.result = handexo::test::runHandexo(args, c.dir, "timeout 30 ");
    return c;
}

std::string passive() {
    return modelFile("studies/paper_passive.xml");
}
std::string admittance() {
    return modelFile("studies/paper_admittance.xml");
}
std::string fuzzInput(const std::string& target, const std::string& name) {
    return std::string(HANDEXO_SOURCE_DIR) + "/tests/fuzz/regressions/" + target + "/" + name;
}

// exit 2, and stderr holds `where` (FILE:LINE) and `what`
void expectBadInput(const Case& c, const std::string& where, const std::string& what) {
    EXPECT_EQ(c.result.code, 2) << c.result.err;
    EXPECT_NE(c.result.err.find(where), std::string::npos) << c.result.err;
    EXPECT_NE(c.result.err.find(what), std::string::npos) << c.result.err;
    EXPECT_EQ(c.result.err.find("internal error"), std::string::npos) << c.result.err;
}

// a run with one setting: exit 2 at the element's FILE:LINE naming the attribute and bound
void expectRejected(const std::string& study, const std::string& setting, const std::string& where,
                    const std::string& what) {
    const Case c = runCli("run " + study + " --out OUT --quiet --set '" + setting + "'");
    SCOPED_TRACE(setting);
    expectBadInput(c, where, what);
    EXPECT_FALSE(fs::exists(c.dir / "OUT" / "summary.json"));
}

nlohmann::json summaryOf(const fs::path& dir) {
    std::ifstream in(dir / "summary.json");
    return nlohmann::json::parse(in);
}

fs::path writeFile(const fs::path& path, const std::string& text) {
    fs::create_directories(path.parent_path());
    std::ofstream(path, std::ios::binary) << text;
    return path;
}

}  // namespace

// ---- hangs ----------------------------------------------------------------------------------

TEST(AdversarialInput, AReportIntervalOfANanosecondIsRefusedByTheFrameCap) {
    expectRejected(passive(), "study.report_interval=1e-9", "paper_passive.xml:11: error: Study",
                   "gives 1.5e+09 frames, more than max_frames = 1000000");
}

TEST(AdversarialInput, AFixedStepBelowTheSmallestIsRefused) {
    expectRejected(passive(), "study.fixed_step=1e-12", "paper_passive.xml:11: error: Study",
                   "fixed_step must be 0 or in [1e-06, 86400] s (got 1e-12)");
}

TEST(AdversarialInput, AHugeGainOrSampleRateIsRefused) {
    expectRejected(admittance(), "controller.kp=1e12",
                   "paper_admittance.xml:22: error: AdmittanceController 'controller'",
                   "kp must be in [0, 1e+06] N*m/rad (got 1e+12)");
    expectRejected(admittance(), "controller.sample_rate=1e9",
                   "paper_admittance.xml:22: error: AdmittanceController 'controller'",
                   "sample_rate must be in [0, 10000] Hz (got 1e+09)");
}

TEST(AdversarialInput, TheControllersSamplesAreCapped) {
    const Case c = runCli("run " + admittance() +
                          " --out OUT --quiet --set controller.sample_rate=10000 --set "
                          "study.duration=2000 --set study.report_interval=0.1");
    expectBadInput(c, "paper_admittance.xml:22: error: AdmittanceController 'controller'",
                   "gives 2e+07 samples, more than the Study's "
                   "max_controller_samples = 10000000");
}

TEST(AdversarialInput, AnIncludeOfADeviceOrAGigabyteIsRefusedAtTheIncludingLine) {
    const fs::path dir = handexo::test::testScratch("handexo_adversarial_files");
    const fs::path zero = writeFile(dir / "zero.xml",
                                    "<handexo version=\"1\">\n"
                                    "  <include file=\"/dev/zero\"/>\n"
                                    "</handexo>\n");
    expectBadInput(runCli("validate " + zero.string()), zero.string() + ":2: error: include:",
                   "included file '/dev/zero' is not a regular file");
    const fs::path big = dir / "big.xml";
    { std::ofstream(big) << "<handexo version=\"1\">"; }
    fs::resize_file(big, std::uintmax_t(1) << 30);  // sparse: a gigabyte that costs nothing
    const fs::path includesBig = writeFile(dir / "includes_big.xml",
                                           "<handexo version=\"1\">\n"
                                           "\n"
                                           "  <include file=\"big.xml\"/>\n"
                                           "</handexo>\n");
    expectBadInput(runCli("validate " + includesBig.string()),
                   includesBig.string() + ":3: error: include:",
                   "is 1073741824 bytes, more than the limit of 16777216 "
                   "(HANDEXO_MAX_MODEL_BYTES)");
}

// ---- aborts ---------------------------------------------------------------------------------

TEST(AdversarialInput, AnAccuracyOutsideZeroToOneIsRefusedNotAborted) {
    for (const char* value : {"10", "1e300", "1", "0"})
        expectRejected(passive(), std::string("study.accuracy=") + value,
                       "paper_passive.xml:11: error: Study 'study'", "accuracy must be in (0, 1)");
}

// ---- internal errors for user mistakes ------------------------------------------------------

TEST(AdversarialInput, DurationsAndIntervalsBeyondAnyRunAreRefused) {
    expectRejected(passive(), "study.duration=1e9", "paper_passive.xml:11: error: Study",
                   "duration must be in (0, 86400] s (got 1e+09)");
    expectRejected(passive(), "study.duration=1e308", "paper_passive.xml:11: error: Study",
                   "duration must be in (0, 86400] s (got 1e+308)");
    expectRejected(passive(), "study.report_interval=1e-300", "paper_passive.xml:11: error: Study",
                   "gives 1.5e+300 frames");
}

TEST(AdversarialInput, AVanishingMassOrAnInfiniteStiffnessIsRefused) {
    expectRejected(admittance(), "controller.m=1e-300",
                   "paper_admittance.xml:22: error: AdmittanceController 'controller'",
                   "m must be in [1e-06, 1e+12] kg (got 1e-300)");
    expectRejected(passive(), "index_ring.stiffness=1e300 1e300 1e300",
                   "hand_exo.xml:26: error: RingBushing 'index_ring'",
                   "stiffness numbers must each be in [0, 1e+08] N/m (number 1 is 1e+300)");
}

TEST(AdversarialInput, BodiesSimbodyWouldRejectAreRefusedBeforeItSeesThem) {
    const fs::path dir = handexo::test::testScratch("handexo_adversarial_bodies");
    const std::string joint =
        "  <PinJoint name=\"j\" parent=\"ground\" child=\"b\"/>\n</handexo>\n";
    const auto body = [&](const std::string& name, const std::string& attributes) {
        return writeFile(dir / name, "<handexo version=\"1\">\n  <Body name=\"b\" " + attributes +
                                         "/>\n" + joint);
    };
    const fs::path massless = body("massless.xml", "mass=\"0\" inertia=\"1 1 1 0 0 0\"");
    expectBadInput(runCli("validate " + massless.string()),
                   massless.string() + ":2: error: Body 'b'", "mass is 0 but the inertia is not");
    const fs::path heavy = body("heavy.xml", "mass=\"1e300\" inertia=\"1 1 1 0 0 0\"");
    expectBadInput(runCli("validate " + heavy.string()), heavy.string() + ":2: error: Body 'b'",
                   "mass must be 0 or in [1e-09, 10000] kg (got 1e+300)");
    const fs::path far = body("far.xml", "mass=\"1\" center_of_mass=\"1e300 0 0\"");
    expectBadInput(runCli("validate " + far.string()), far.string() + ":2: error: Body 'b'",
                   "center_of_mass numbers must each be in [-100, 100] m");
    const fs::path axis = writeFile(dir / "axis.xml",
                                    "<handexo version=\"1\">\n  <Body name=\"b\" mass=\"1\" "
                                    "inertia=\"1 1 1 0 0 0\"/>\n  <PinJoint name=\"j\" "
                                    "parent=\"ground\" child=\"b\" axis=\"1e300 0 0\"/>\n"
                                    "</handexo>\n");
    expectBadInput(runCli("validate " + axis.string()), axis.string() + ":3: error: PinJoint 'j'",
                   "axis numbers must each be in [-1e+06, 1e+06]");
}

// ---- silent corruption from recordings ------------------------------------------------------

TEST(AdversarialInput, ATruncatedOrCorruptMatFileIsRefusedNamingTheVariable) {
    const Case truncated =
        runCli("process --device " + fuzzInput("mat_file", "truncated_plain.mat") + " --out OUT");
    expectBadInput(truncated, "truncated_plain.mat: error:", "variable 'force_z'");
    EXPECT_FALSE(fs::exists(truncated.dir / "OUT" / "session_summary.json"));
    const Case packed = runCli("process --device " +
                               fuzzInput("mat_file", "truncated_compressed.mat") + " --out OUT");
    expectBadInput(packed,
                   "truncated_compressed.mat: error:", "compressed data ends before its end");
    const Case corrupt = runCli("process --device " +
                                fuzzInput("mat_file", "corrupt_compressed.mat") + " --out OUT");
    expectBadInput(corrupt, "corrupt_compressed.mat: error:", "compressed data is corrupt");
}

TEST(AdversarialInput, AMatFileDeclaringMoreThanItHoldsIsRefusedBeforeAllocating) {
    expectBadInput(
        runCli("process --device " + fuzzInput("mat_file", "declares_134M_elements.mat") +
               " --out OUT"),
        "declares_134M_elements.mat: error:",
        "variable 'time': declares 1.34218e+08 elements, more than the limit of 10000000");
    expectBadInput(
        runCli("process --device " + fuzzInput("mat_file", "declares_2g_rows.mat") + " --out OUT"),
        "declares_2g_rows.mat: error:", "variable 'time': declares 2.14748e+09");
}

// ---- finite but absurd data -----------------------------------------------------------------

namespace {
// the shipped device file with the last field of line `line` (1-based) replaced by `value`
fs::path deviceWith(const fs::path& dir, const std::string& prefix, int line,
                    const std::string& value) {
    std::ifstream in(modelFile("sessions/passive_40bpm/device.csv"), std::ios::binary);
    std::string text, l;
    int n = 0;
    while (std::getline(in, l))
        text += (++n == line ? l.substr(0, l.rfind(',') + 1) + value : l) + "\n";
    return writeFile(dir / "device.csv", prefix + text);
}
}  // namespace

TEST(AdversarialInput, AnAbsurdOrGarbledDeviceValueIsRefusedAtItsLine) {
    const fs::path dir = handexo::test::testScratch("handexo_adversarial_device");
    const fs::path huge = deviceWith(dir, "", 10, "1e300");
    const Case c = runCli("process --device " + huge.string() + " --position-unit ticks --out OUT");
    expectBadInput(c, huge.string() + ":10: error:", "is 1e+300 N; expected at most 1e+06 N");
    const fs::path nul = deviceWith(dir, "", 12, std::string("\0garbage", 8));
    expectBadInput(runCli("process --device " + nul.string() + " --out OUT"),
                   nul.string() + ":12: error:", "a NUL byte");
}

TEST(AdversarialInput, AByteOrderMarkIsSkippedOnPurpose) {
    const fs::path dir = handexo::test::testScratch("handexo_adversarial_bom");
    const fs::path bom = deviceWith(dir, "\xEF\xBB\xBF", 0, "");
    const Case with =
        runCli("process --device " + bom.string() + " --position-unit ticks --out OUT --quiet");
    ASSERT_EQ(with.result.code, 0) << with.result.err;
    const Case without =
        runCli("process --device " + modelFile("sessions/passive_40bpm/device.csv") +
               " --position-unit ticks --out OUT --quiet");
    ASSERT_EQ(without.result.code, 0) << without.result.err;
    EXPECT_EQ(handexo::test::readText(with.dir / "OUT" / "cycles.csv"),
              handexo::test::readText(without.dir / "OUT" / "cycles.csv"));
}

TEST(AdversarialInput, AStiffnessOrAmplitudeBeyondTheModelIsRefused) {
    expectRejected(passive(), "index_ring.stiffness=1e12 1e12 1e12",
                   "hand_exo.xml:26: error: RingBushing 'index_ring'",
                   "stiffness numbers must each be in [0, 1e+08] N/m (number 1 is 1e+12)");
    expectRejected(passive(), "mcp_motion.amplitude_deg=1e6",
                   "paper_passive.xml:15: error: PrescribedCoordinate 'mcp_motion'",
                   "amplitude_deg must be in [-57295.8, 57295.8] deg (got 1e+06)");
    expectRejected(passive(), "mcp_motion.amplitude_deg=1000",
                   "paper_passive.xml:15: error: PrescribedCoordinate 'mcp_motion'",
                   "outside the range [0, 90] deg of coordinate 'mcp_flexion'");
}

// ---- messages that lose the place -----------------------------------------------------------

TEST(AdversarialInput, AnIncludeOfADirectoryOrDevNullNamesTheIncludingLine) {
    const fs::path dir = handexo::test::testScratch("handexo_adversarial_includes");
    const fs::path folder = writeFile(dir / "folder.xml",
                                      "<handexo version=\"1\">\n"
                                      "  <include file=\".\"/>\n"
                                      "</handexo>\n");
    expectBadInput(runCli("validate " + folder.string()),
                   folder.string() + ":2: error: include:", "is a directory, not a file");
    const fs::path null = writeFile(dir / "null.xml",
                                    "<handexo version=\"1\">\n\n"
                                    "  <include file=\"/dev/null\"/>\n"
                                    "</handexo>\n");
    expectBadInput(runCli("validate " + null.string()),
                   null.string() + ":3: error: include:", "'/dev/null' is not a regular file");
}

TEST(AdversarialInput, ARecordingThatCannotBeOpenedNamesTheSessionLine) {
    const fs::path dir = handexo::test::testScratch("handexo_adversarial_session");
    const fs::path session = writeFile(dir / "session.xml",
                                       "<handexo version=\"1\">\n"
                                       "  <Processing name=\"p\"/>\n"
                                       "  <Session name=\"s\" "
                                       "device=\"missing.csv\"/>\n"
                                       "</handexo>\n");
    expectBadInput(runCli("process " + session.string() + " --out OUT"),
                   session.string() + ":3: error: Session 's': device:",
                   "missing.csv' cannot be opened: No such file or directory");
}

// ---- runs that fail loudly ------------------------------------------------------------------

TEST(AdversarialInput, ADivergingRunStopsAsUnstableWithItsRowsAndExitThree) {
    const Case c =
        runCli("run " + passive() + " --out OUT --quiet --set 'index_ring.stiffness=1e8 1e8 1e8'");
    EXPECT_EQ(c.result.code, 3) << c.result.err;
    EXPECT_NE(c.result.err.find("handexo: unstable at t = "), std::string::npos) << c.result.err;
    const auto summary = summaryOf(c.dir / "OUT");
    EXPECT_EQ(summary["status"], "unstable");
    const std::string message = summary["message"];
    EXPECT_NE(message.find("the ring force reached"), std::string::npos) << message;
    // the rows up to the stop are kept, and their last is the stop's frame
    const int frames = summary["frames"];
    EXPECT_GT(frames, 10);
    EXPECT_LT(frames, 1501);
    std::ifstream csv(c.dir / "OUT" / "timeseries.csv");
    int lines = 0;
    for (std::string l; std::getline(csv, l);) ++lines;
    EXPECT_EQ(lines, frames + 1);
}

TEST(AdversarialInput, AWallTimeLimitStopsARunAsATimeout) {
    const Case c = runCli("run " + passive() + " --out OUT --quiet --max-wall-time 0.000001");
    EXPECT_EQ(c.result.code, 3) << c.result.err;
    const auto summary = summaryOf(c.dir / "OUT");
    EXPECT_EQ(summary["status"], "timeout");
    EXPECT_NE(summary["message"].get<std::string>().find("wall-time limit of 1e-06 s"),
              std::string::npos);
    const Case attribute =
        runCli("run " + passive() + " --out OUT --quiet --set study.max_wall_time=0.000001");
    EXPECT_EQ(attribute.result.code, 3) << attribute.result.err;
}

TEST(AdversarialInput, ASweepRecordsAStoppedCaseAndGoesOn) {
    const fs::path dir = handexo::test::testScratch("handexo_adversarial_sweep");
    const fs::path sweep =
        writeFile(dir / "sweep.xml",
                  "<handexo version=\"1\">\n  <Sweep name=\"s\" study=\"" + passive() +
                      "\">\n    <Set parameter=\"study.duration\" value=\"0.2\"/>\n"
                      "    <Case name=\"calm\"/>\n"
                      "    <Case name=\"stiff\" set=\"index_ring.stiffness=1e8 1e8 1e8\"/>\n"
                      "  </Sweep>\n</handexo>\n");
    const Case c = runCli("sweep " + sweep.string() + " --out OUT --jobs 1 --quiet");
    ASSERT_EQ(c.result.code, 0) << c.result.err;
    const std::string csv = handexo::test::readText(c.dir / "OUT" / "summary.csv");
    EXPECT_NE(csv.find("\ncalm,done,,"), std::string::npos) << csv;
    EXPECT_NE(csv.find("\nstiff,unstable,\"unstable at t = "), std::string::npos) << csv;
    // a rerun keeps the verdict: nothing runs again
    const CommandResult again =
        handexo::test::runHandexo("sweep " + sweep.string() + " --out OUT --jobs 1", c.dir);
    EXPECT_EQ(again.code, 0);
    EXPECT_NE(again.err.find("1 unstable or timed out, 2 from before"), std::string::npos)
        << again.err;
}
