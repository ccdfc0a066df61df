// The comparison with the paper's numbers, on made-up cases whose verdicts are known.

#include <gtest/gtest.h>

#include "handexo/base/Diagnostics.h"
#include "handexo/paper/PaperReport.h"

using namespace handexo;

namespace {

PaperCase admittance(double m, double kp, double peak, bool oscillating = false) {
    PaperCase c;
    c.id = "m" + std::to_string(m) + "_kp" + std::to_string(kp);
    c.mode = "admittance";
    c.m = m;
    c.c = 0.01;
    c.kp = kp;
    c.kd = 0;
    c.closingMeanTorque = m >= 10 ? -0.05 : 0.04;
    c.summary = {{"peak_ring_force_z", peak},
                 {"peak_ring_force_z_closing", peak},
                 {"oscillating", oscillating},
                 {"oscillation_index", oscillating ? 0.4 : 0.05},
                 {"mean_activation_flexors", m >= 10 ? 0.06 : 0.04},
                 {"mean_activation_extensors", m >= 10 ? 0.09 : 0.07}};
    return c;
}

// the paper's own story: every statement true
std::vector<PaperCase> paperLike() {
    PaperCase passive;
    passive.id = "passive";
    passive.mode = "passive";
    passive.closingMeanTorque = 0;
    passive.summary = {{"peak_ring_force_z", 1.449},      {"peak_ring_force_z_closing", 1.449},
                       {"peak_motor_angle_deg", 13.8},    {"oscillating", false},
                       {"mean_activation_flexors", 0.05}, {"mean_activation_extensors", 0.08}};
    return {passive,
            admittance(0.1, 0.1, 1.2),
            admittance(0.1, 1, 0.8),
            admittance(0.1, 2, 0.7, true),
            admittance(0.01, 0.1, 1.1),
            admittance(0.01, 0.5, 0.7),
            admittance(0.01, 1, 0.52),
            admittance(0.01, 1.5, 0.6, true),
            admittance(1, 1, 1.3),
            admittance(10, 1, 2.5)};
}

}  // namespace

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
