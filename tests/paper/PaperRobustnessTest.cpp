// The robustness table and the combinations it singles out, on made-up outcomes.

#include <gtest/gtest.h>

#include <set>
#include <sstream>

#include "PaperTestCases.h"
#include "handexo/paper/PaperRobustness.h"

namespace handexo {
namespace {

VariantOutcome outcome(const std::string& name, const std::string& family,
                       std::vector<PaperCase> cases, std::vector<std::string> settings = {}) {
    VariantOutcome o;
    o.variant = {name, family, "test variant " + name, "/models/studies/paper.xml",
                 std::move(settings)};
    o.cases = std::move(cases);
    o.claims = comparePaper(o.cases);
    return o;
}

std::vector<std::vector<std::string>> csvRows(const std::string& csv) {
    std::vector<std::vector<std::string>> rows;
    std::stringstream in(csv);
    for (std::string line; std::getline(in, line);) {
        std::vector<std::string> fields;
        std::string field;
        bool quoted = false;
        for (char c : line) {
            if (c == '"')
                quoted = !quoted;
            else if (c == ',' && !quoted) {
                fields.push_back(field);
                field.clear();
            } else
                field += c;
        }
        fields.push_back(field);
        rows.push_back(fields);
    }
    return rows;
}

TEST(PaperRobustness, TheTableHasARowPerStatementAndAColumnPerVariant) {
    const auto baselineCases = test::paperLike();
    const auto baseline = comparePaper(baselineCases);
    auto calm = test::paperLike();
    calm[3].summary["oscillating"] = false;  // m = 0.1, kp = 2 calm under this variant
    auto diverged = test::paperLike();
    diverged[6].status = "unstable";
    diverged[6].summary = nlohmann::json();
    const std::vector<VariantOutcome> outcomes = {outcome("calm_loop", "loop", calm),
                                                  outcome("diverging", "motion", diverged)};
    const auto rows = csvRows(robustnessCsv(baseline, outcomes));
    ASSERT_EQ(rows.size(), 18u);
    EXPECT_EQ(rows[0],
              (std::vector<std::string>{"statement", "baseline", "calm_loop", "diverging"}));
    for (std::size_t i = 1; i < rows.size(); ++i) {
        ASSERT_EQ(rows[i].size(), 4u) << i;
        EXPECT_EQ(rows[i][0], baseline[i - 1].quantity);
        EXPECT_EQ(rows[i][1], "yes");
        for (std::size_t j = 2; j < 4; ++j)
            EXPECT_TRUE(rows[i][j] == "yes" || rows[i][j] == "no" || rows[i][j] == "n/a");
    }
    // the oscillation statement of m = 0.1, kp = 2 fails in the calm loop only
    for (std::size_t i = 1; i < rows.size(); ++i)
        if (rows[i][0] == "m = 0.1, kp = 2 oscillates") {
            EXPECT_EQ(rows[i][2], "no");
            EXPECT_EQ(rows[i][3], "yes");
        }
    const std::string md = robustnessMarkdown(baseline, outcomes, "10 runs\n");
    EXPECT_NE(md.find("- m = 0.1, kp = 2 oscillates (the paper: yes; baseline: yes): depends on "
                      "the formulation: holds in the baseline, diverging; fails in calm_loop."),
              std::string::npos)
        << md;
    EXPECT_NE(md.find("**holds everywhere**"), std::string::npos);
    const auto quantities = csvRows(robustnessQuantitiesCsv(baselineCases, outcomes));
    ASSERT_EQ(quantities.size(), 4u);  // header, baseline, two variants
    EXPECT_EQ(quantities[1][0], "baseline");
    EXPECT_NEAR(std::stod(quantities[1][3]), 100 * (1 - 0.52 / 1.449), 1e-4);
}

TEST(PaperRobustness, FixersAndBreakersOfDifferentFamiliesAreCombined) {
    // baseline: two statements fail (m = 0.1, kp = 2 calm; m = 10 peak below passive)
    auto base = test::paperLike();
    base[3].summary["oscillating"] = false;
    base[9].summary["peak_ring_force_z"] = 1.3;
    const auto baseline = comparePaper(base);
    auto fixOscillation = base;
    fixOscillation[3].summary["oscillating"] = true;
    auto fixResistance = base;
    fixResistance[9].summary["peak_ring_force_z"] = 2.5;
    auto breaks = base;
    breaks[5].summary["oscillating"] = true;  // m = 0.01, kp = 0.5 no longer calm
    const std::vector<VariantOutcome> outcomes = {
        outcome("a", "loop", fixOscillation, {"controller.sample_rate=155"}),
        outcome("b", "motion", fixResistance, {"mcp_motion.shape=minimum_jerk"}),
        outcome("c", "geometry", breaks, {"thumb_ring.stiffness=1 1 1"}),
        outcome("d", "geometry", base)};
    const auto combos = singledOutCombinations(baseline, outcomes);
    ASSERT_EQ(combos.size(), 1u);  // all fixers = the one pair; one breaker alone is no combination
    EXPECT_EQ(combos[0].family, "combination");
    EXPECT_EQ(combos[0].settings, (std::vector<std::string>{"controller.sample_rate=155",
                                                            "mcp_motion.shape=minimum_jerk"}));
    // two breakers of two families are combined too
    auto breaks2 = base;
    breaks2[4].summary["oscillating"] = true;
    auto withTwoBreakers = outcomes;
    withTwoBreakers.push_back(outcome("e", "admittance", breaks2, {"controller.force_cutoff=10"}));
    const auto combos2 = singledOutCombinations(baseline, withTwoBreakers);
    ASSERT_EQ(combos2.size(), 2u);
    EXPECT_EQ(combos2[1].name, "all_breakers");
    EXPECT_EQ(combos2[1].settings.size(), 2u);
    EXPECT_TRUE(singledOutCombinations(baseline, {}).empty());
}

TEST(PaperRobustness, EveryVariantNamesItsChoiceAndAFamily) {
    const auto variants = robustnessVariants("/m");
    EXPECT_GE(variants.size(), 10u);
    std::set<std::string> names, families;
    for (const auto& v : variants) {
        EXPECT_TRUE(names.insert(v.name).second) << v.name;
        families.insert(v.family);
        EXPECT_FALSE(v.description.empty());
        EXPECT_EQ(v.sweep.rfind("/m/studies/paper", 0), 0u) << v.sweep;
        EXPECT_TRUE(!v.settings.empty() || v.sweep != "/m/studies/paper.xml") << v.name;
    }
    EXPECT_EQ(families,
              (std::set<std::string>{"motion", "admittance", "loop", "friction", "geometry"}));
}

}  // namespace
}  // namespace handexo
