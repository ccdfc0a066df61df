// The comparison with the paper's numbers, on made-up cases whose verdicts are known.

#include <gtest/gtest.h>

#include "PaperTestCases.h"
#include "handexo/base/Diagnostics.h"
#include "handexo/paper/PaperReport.h"

using namespace handexo;

using test::paperLike;

TEST(PaperReport, ThePapersOwnNumbersAgreeEverywhere) {
    const auto claims = comparePaper(paperLike());
    EXPECT_EQ(claims.size(), 17u);
    for (const auto& c : claims) EXPECT_TRUE(c.agrees) << c.quantity << ": " << c.ours;
    const std::string md = paperComparisonMarkdown(claims);
    EXPECT_NE(md.find("17 of 17 agree"), std::string::npos);
}

TEST(PaperReport, DisagreementsAreSaid) {
    auto cases = paperLike();
    cases[3].summary["oscillating"] = false;      // m = 0.1, kp = 2 calm
    cases[6].summary["peak_ring_force_z"] = 1.0;  // the best case is not the smallest
    const auto claims = comparePaper(cases);
    int disagree = 0;
    std::string which;
    for (const auto& c : claims)
        if (!c.agrees) {
            ++disagree;
            which += c.quantity + "; ";
        }
    EXPECT_EQ(disagree, 4) << which;  // oscillation, the peak force, its reduction, m-monotony
    const std::string md = paperComparisonMarkdown(claims);
    EXPECT_NE(md.find("- m = 0.1, kp = 2 oscillates: the paper says yes, we get no."),
              std::string::npos)
        << md;
    EXPECT_NE(md.find("smallest of our calm cases: m0.100000_kp2.000000 at 0.700 N"),
              std::string::npos)
        << md;
}

TEST(PaperReport, NamesACaseItNeeds) {
    auto cases = paperLike();
    cases.erase(cases.begin() + 9);  // m = 10
    try {
        comparePaper(cases);
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("no admittance case with m = 10 and kp = 1"),
                  std::string::npos)
            << e.what();
    }
}

TEST(PaperReport, ADivergedCaseOscillatesAndLeavesItsNumbersUndecided) {
    auto cases = paperLike();
    // m = 0.01, kp = 1 diverged: it is not calm, and the statements on its peak force,
    // activations and torque have no number to judge
    cases[6].status = "unstable";
    cases[6].summary = nlohmann::json();
    cases[6].closingMeanTorque = NAN;
    const auto claims = comparePaper(cases);
    ASSERT_EQ(claims.size(), 17u);
    int undecided = 0;
    for (const auto& c : claims) {
        if (!c.decided) {
            ++undecided;
            EXPECT_FALSE(c.agrees) << c.quantity;
        }
        if (c.quantity.rfind("m = 0.1, kp = 2 oscillates", 0) == 0) {
            EXPECT_TRUE(c.decided);
        }
        if (c.quantity.rfind("kp up to 1", 0) == 0) {
            EXPECT_TRUE(c.decided);
            EXPECT_FALSE(c.agrees);  // a diverged case is not calm
        }
    }
    // its two peak forces and two reductions, the mass trend, the torque sign, two activations
    EXPECT_EQ(undecided, 8);
    EXPECT_NE(paperComparisonMarkdown(claims).find("| n/a |"), std::string::npos);
}

TEST(PaperReport, PhasePeaksSayWhenTheRunPeaksAfterTheStop) {
    auto cases = paperLike();
    cases[0].summary["peak_ring_force_z_opening"] = 0.5;
    cases[0].summary["peak_ring_force_z_after_stop"] = 0.1;
    cases[6].summary["peak_ring_force_z_opening"] = 0.3;
    cases[6].summary["peak_ring_force_z_after_stop"] = 0.9;
    cases[7].status = "unstable";
    const std::string md = phasePeaksMarkdown(cases);
    EXPECT_NE(md.find("| passive | 1.449 | 0.500 | 0.100 | closing |"), std::string::npos) << md;
    EXPECT_NE(md.find("| 0.520 | 0.300 | 0.900 | **after the stop** |"), std::string::npos) << md;
    EXPECT_NE(md.find("n/a (unstable)"), std::string::npos) << md;
}
