// handexo calibrate and handexo tune as a user runs them: bad input is exit 2 with the reason,
// and nothing is written.

#include <gtest/gtest.h>

#include "CliTestSupport.h"

namespace handexo::test {
namespace {

namespace fs = std::filesystem;

const std::string kSession = modelFile("sessions/passive_40bpm/session.xml");

TEST(CalibrateCommand, BadInputIsExitTwoWithTheReasonAndWritesNothing) {
    const auto dir = testScratch("handexo_cli_calibrate");
    const std::string out = (dir / "out").string();
    auto run = [&](const std::string& args) {
        return runHandexo("calibrate " + modelFile("studies/paper_passive.xml") + " --session " +
                              kSession + " --out " + out + " " + args,
                          dir);
    };
    CommandResult r = run("--fit motr.damping");
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("--fit 'motr.damping': the study has no component 'motr'; did you mean "
                         "'motor'?"),
              std::string::npos)
        << r.err;
    r = run("--fit motor.damping --signals force_w");
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("--signals 'force_w'"), std::string::npos) << r.err;
    r = runHandexo("calibrate " + modelFile("studies/paper_passive.xml") + " --session " +
                       dir.string() + " --fit motor.damping --out " + out,
                   dir);
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("is a folder without cycles.csv"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out));
}

TEST(CalibrateCommand, TargetsInsteadOfASessionAreCheckedBeforeAnythingRuns) {
    const auto dir = testScratch("handexo_cli_calibrate_target");
    const std::string out = (dir / "out").string();
    auto run = [&](const std::string& args) {
        return runHandexo("calibrate " + modelFile("studies/paper_passive.xml") +
                              " --fit motor.damping:0.01..1 --out " + out + " " + args,
                          dir);
    };
    CommandResult r = run("--target peak_ring_force_z=abc");
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("the value of 'peak_ring_force_z' is 'abc', expected a finite number"),
              std::string::npos)
        << r.err;
    r = run("");
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("give --session"), std::string::npos) << r.err;
    r = run("--target peak_ring_force_z=1.4 --session " + kSession);
    EXPECT_EQ(r.code, 2);
    r = run("--target peak_ring_forse_z=1.4 --accuracy 0");
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("'peak_ring_forse_z': the run's summary.json has no number of that name"),
              std::string::npos)
        << r.err;
    EXPECT_FALSE(fs::exists(out));
}

TEST(TuneCommand, BadInputIsExitTwoWithTheReasonAndWritesNothing) {
    const auto dir = testScratch("handexo_cli_tune");
    const std::string out = (dir / "out").string();
    auto run = [&](const std::string& args) {
        return runHandexo(
            "tune " + modelFile("studies/paper_admittance.xml") + " --out " + out + " " + args,
            dir);
    };
    CommandResult r = run("--vary study.oscillation_threshold");
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("--vary 'study.oscillation_threshold': give a finite range, as "
                         "study.oscillation_threshold:lo..hi"),
              std::string::npos)
        << r.err;
    r = run("--vary controller.kp:0.1..10:log --constraint oscillating");
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("--constraint 'oscillating': expected"), std::string::npos) << r.err;
    r = run("--vary controller.kp:0.1..10:log --across controller.m");
    EXPECT_EQ(r.code, 2);
    r = run("--vary controller.kp:0.1..10:log --scenario " + (dir / "none.xml").string());
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("none.xml"), std::string::npos) << r.err;
    r = run("--vary controller.kp:0.1..10:log --across 'controller.kq:1,2'");
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("did you mean 'kp'?"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace handexo::test
