// handexo paper: every output the issue names, from a shortened run of the paper's cases.

#include <nlohmann/json.hpp>

#include "CliTestSupport.h"

using namespace handexo::test;
namespace fs = std::filesystem;

TEST(PaperCommand, WritesTheTableTheComparisonAndTheFigures) {
    const fs::path dir = testScratch("handexo_paper_cli");
    const CommandResult r = runHandexo(
        "paper --out " + (dir / "out").string() + " --set study.duration=0.3 --quiet", dir);
    ASSERT_EQ(r.code, 0) << r.err;
    const std::string table = readText(dir / "out/paper_summary.csv");
    EXPECT_EQ(table.rfind("case,mode,m,c,kp,kd,", 0), 0u) << table.substr(0, 200);
    EXPECT_NE(table.find("\npassive,passive,,,,,"), std::string::npos);
    EXPECT_NE(table.find("\nm0.01_kp1,admittance,0.01,0.01,1,0,"), std::string::npos);
    int rows = 0;
    for (char c : table) rows += c == '\n';
    EXPECT_EQ(rows, 11);  // header and ten cases
    const std::string comparison = readText(dir / "out/paper_comparison.md");
    for (const char* claim :
         {"| passive: peak ring force over the cycle (N) | slightly under 1.45",
          "m = 0.01, kp = 1: reduction from passive", "m = 0.1, kp = 2 oscillates",
          "m = 10: peak ring force above passive"})
        EXPECT_NE(comparison.find(claim), std::string::npos) << claim;
    for (const char* fig : {"fig7", "fig8", "fig9", "fig10", "fig11", "fig11_bars"})
        for (const char* ext : {".gp", ".png", ".svg"}) {
            const fs::path f = dir / "out/figures" / (std::string(fig) + ext);
            EXPECT_TRUE(fs::exists(f) && fs::file_size(f) > 100) << f;
        }
    // Fig. 11 as the paper draws it: a curve per case and muscle group
    const std::string fig11 = readText(dir / "out/figures/fig11_activation.csv");
    EXPECT_EQ(fig11.rfind("time,passive_flexors,passive_extensors,m0.01_kp0.1_flexors,", 0), 0u)
        << fig11.substr(0, 200);
    // the pictures, drawn by headless Chromium where it is installed (else the command says why)
    for (const char* fig : {"fig2b.png", "fig12.png"}) {
        const fs::path f = dir / "out/figures" / fig;
        if (r.err.find("headless Chromium is not installed") != std::string::npos)
            EXPECT_FALSE(fs::exists(f));
        else
            EXPECT_TRUE(fs::exists(f) && fs::file_size(f) > 10000) << f << "\n" << r.err;
    }
    for (const char* f : {"states.csv", "model.xml"})
        EXPECT_TRUE(fs::exists(dir / "out/cases/passive" / f)) << f;
    // the cases again, 0.5 s longer: the peak force by phase, Figs. 8-9 drawn from them with the
    // phases shaded
    EXPECT_NE(comparison.find("## Peak ring force by phase of the motion"), std::string::npos);
    EXPECT_NE(comparison.find("| m0.01_kp1 | "), std::string::npos);
    const auto summary =
        nlohmann::json::parse(readText(dir / "out/after_stop/cases/passive/summary.json"));
    EXPECT_EQ(summary["frames"].get<int>(), 801);  // 0.8 s at 1 ms
    const std::string fig8 = readText(dir / "out/figures/fig8.gp");
    EXPECT_NE(fig8.find("'../after_stop/cases/m0.01_kp1/timeseries.csv'"), std::string::npos);
    EXPECT_NE(fig8.find("set object 1 rect from 0, graph 0 to "), std::string::npos) << fig8;
    EXPECT_NE(fig8.find("'opening'"), std::string::npos);
}

TEST(PaperCommand, RobustnessWritesTheTableOfStatementsByVariantAndItsFigures) {
    // every variant and the combinations it singles out, on runs of 0.2 s (the user's --set wins
    // over a variant's own duration); the table's content is tested in PaperRobustnessTest
    const fs::path dir = testScratch("handexo_paper_robustness_cli");
    const CommandResult r = runHandexo("paper --robustness --out " + (dir / "out").string() +
                                           " --set study.duration=0.2 --jobs 2 --quiet",
                                       dir);
    ASSERT_EQ(r.code, 0) << r.err;
    const fs::path out = dir / "out/robustness";
    const std::string csv = readText(out / "robustness.csv");
    EXPECT_EQ(
        csv.rfind("statement,baseline,minimum_jerk,constant_speed,four_cycles_40bpm,ring_path,"
                  "force_10hz,sampled_155hz,sampled_155hz_delay1,sampled_155hz_delay2,"
                  "coulomb_half,gear_axis_proximal,gear_axis_dorsal,thumb_ring_table2",
                  0),
        0u)
        << csv.substr(0, 300);
    int rows = 0;
    for (char c : csv) rows += c == '\n';
    EXPECT_EQ(rows, 18);  // header and the 17 statements
    const std::string md = readText(out / "robustness.md");
    for (const char* part : {"## The variants", "## The statements", "## In short", "## Runs"})
        EXPECT_NE(md.find(part), std::string::npos) << part;
    // a variant that moves the passive run was re-calibrated to the baseline's passive numbers
    EXPECT_TRUE(fs::exists(out / "minimum_jerk/calibration/calibration.xml"));
    for (const char* fig : {"robustness_force", "robustness_oscillation", "robustness_activation"})
        EXPECT_TRUE(fs::exists(out / (std::string(fig) + ".png")) &&
                    fs::file_size(out / (std::string(fig) + ".png")) > 1000)
            << fig;
}
