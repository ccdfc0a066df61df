// handexo view and handexo snapshot as a user runs them (the pictures themselves are checked by
// the browser test, viewer/test/browser.test.mjs).

#include <nlohmann/json.hpp>

#include "CliTestSupport.h"

using namespace handexo::test;
namespace fs = std::filesystem;

TEST(ViewCommand, RunWritesWhatTheViewerNeedsAndViewWritesOnePage) {
    const fs::path dir = testScratch("handexo_view_cli");
    const std::string run = (dir / "run").string();
    CommandResult r = runHandexo("run " + modelFile("studies/paper_passive.xml") + " --out " + run +
                                     " --set study.duration=0.05 --quiet",
                                 dir);
    ASSERT_EQ(r.code, 0) << r.err;
    for (const char* f : {"model.xml", "states.csv", "timeseries.csv", "summary.json"})
        EXPECT_TRUE(fs::exists(fs::path(run) / f)) << f;
    // the flattened model holds the --set edit
    EXPECT_NE(readText(fs::path(run) / "model.xml").find("duration=\"0.05\""), std::string::npos);
    r = runHandexo("view " + run, dir);
    ASSERT_EQ(r.code, 0) << r.err;
    const std::string page = readText(fs::path(run) / "view.html");
    EXPECT_NE(page.find("\"format\":\"handexo-view\""), std::string::npos);
    EXPECT_EQ(page.find("__HANDEXO_VIEWER_DATA__"), std::string::npos);
    EXPECT_EQ(page.find("<script src="), std::string::npos);  // nothing loaded from elsewhere
    EXPECT_EQ(page.find("https://"), std::string::npos);
    // a model file at rest
    r = runHandexo("view " + modelFile("hand_exo.xml") + " --out " + (dir / "m.html").string(),
                   dir);
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_TRUE(fs::exists(dir / "m.html"));
}

TEST(ViewCommand, BadInputIsExitTwoWithNothingWritten) {
    const fs::path dir = testScratch("handexo_view_cli");
    CommandResult r = runHandexo("view " + (dir / "nothing").string(), dir);
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("no such run folder or model file"), std::string::npos) << r.err;
    fs::create_directories(dir / "empty");
    r = runHandexo("view " + (dir / "empty").string(), dir);
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("model.xml: missing"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir / "empty/view.html"));
    r = runHandexo("snapshot " + modelFile("hand_exo.xml") + " --out x.png --size 12x", dir);
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("--size '12x': expected WIDTHxHEIGHT"), std::string::npos) << r.err;
    r = runHandexo("snapshot " + modelFile("hand_exo.xml") + " --out x.png --time 1 --frame 2",
                   dir);
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("give one of --time, --frame and --frames"), std::string::npos) << r.err;
}

TEST(ViewCommand, MissingToolsSayWhatToInstall) {
    const fs::path dir = testScratch("handexo_view_cli");
    CommandResult r = runHandexo(
        "view " + modelFile("hand_exo.xml") + " --out " + (dir / "m.html").string(), dir);
    ASSERT_EQ(r.code, 0) << r.err;
    // (environment variables for one command)
    const std::string noPage = "HANDEXO_VIEWER_PAGE=/nonexistent/page.html ";
    const std::string noChromium = "HANDEXO_CHROMIUM=/nonexistent/chromium ";
    auto withEnv = [&](const std::string& env, const std::string& args) {
        const std::string out = (dir / "stdout").string(), err = (dir / "stderr").string();
        const int status =
            std::system((env + HANDEXO_EXE + " " + args + " >" + out + " 2>" + err).c_str());
        return std::make_pair(WIFEXITED(status) ? WEXITSTATUS(status) : -1, readText(err));
    };
    auto [code, err] = withEnv(
        noPage, "view " + modelFile("hand_exo.xml") + " --out " + (dir / "n.html").string());
    EXPECT_EQ(code, 2);
    EXPECT_NE(err.find("apt-get install nodejs npm"), std::string::npos) << err;
    EXPECT_FALSE(fs::exists(dir / "n.html"));
    std::tie(code, err) = withEnv(
        noChromium, "snapshot " + modelFile("hand_exo.xml") + " --out " + (dir / "n.png").string());
    EXPECT_EQ(code, 2);
    EXPECT_NE(err.find("apt-get install chromium"), std::string::npos) << err;
    EXPECT_FALSE(fs::exists(dir / "n.png"));
    std::tie(code, err) = withEnv(noPage, "run " + modelFile("studies/paper_passive.xml") +
                                              " --out " + (dir / "r").string() + " --view --quiet");
    EXPECT_EQ(code, 2);
    EXPECT_FALSE(fs::exists(dir / "r"));  // refused before the run
}

TEST(ViewCommand, ASweepWithStatesCanBeViewedCaseByCase) {
    const fs::path dir = testScratch("handexo_view_cli");
    const fs::path sweep = dir / "sweep.xml";
    std::ofstream(sweep) << "<handexo version=\"1\">\n<Sweep name=\"v\" study=\""
                         << modelFile("studies/paper_admittance.xml") << "\">\n"
                         << "<Set parameter=\"study.duration\" value=\"0.05\"/>\n"
                         << "<Case name=\"soft\" set=\"controller.kp=0.5\"/>\n"
                         << "<Case name=\"plain\"/>\n</Sweep>\n</handexo>\n";
    CommandResult r =
        runHandexo("sweep " + sweep.string() + " --out " + (dir / "s").string() + " --quiet", dir);
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_FALSE(fs::exists(dir / "s/cases/soft/states.csv"));  // not unless asked
    r = runHandexo(
        "sweep " + sweep.string() + " --out " + (dir / "t").string() + " --states --quiet", dir);
    ASSERT_EQ(r.code, 0) << r.err;
    // the case's own model: its setting (held in the State when it ran) is in its model.xml
    EXPECT_NE(readText(dir / "t/cases/soft/model.xml").find("kp=\"0.5\""), std::string::npos);
    EXPECT_EQ(readText(dir / "t/cases/plain/model.xml").find("kp=\"0.5\""), std::string::npos);
    r = runHandexo("view " + (dir / "t/cases/soft").string() + " " +
                       (dir / "t/cases/plain").string() + " --out " + (dir / "v.html").string(),
                   dir);
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_NE(readText(dir / "v.html").find("\"label\":\"plain\""), std::string::npos);
}
