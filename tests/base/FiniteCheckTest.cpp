#include <gtest/gtest.h>

#include <cmath>

#include "handexo/base/FiniteCheck.h"

using namespace handexo;

TEST(FiniteCheck, FindsEachColumnsFirstNonFiniteValueAndCountsThem) {
    Table t({"time", "a", "b"});
    t.appendRow({0, 1, 2});
    t.appendRow({1, NAN, 2});
    t.appendRow({2, INFINITY, -INFINITY});
    const auto found = findNonFinite(t);
    ASSERT_EQ(found.size(), 2u);
    EXPECT_EQ(found[0].column, "a");
    EXPECT_EQ(found[0].row, 1u);
    EXPECT_EQ(found[0].count, 2u);
    EXPECT_TRUE(std::isnan(found[0].value));
    EXPECT_EQ(found[1].column, "b");
    EXPECT_EQ(found[1].row, 2u);
    EXPECT_TRUE(findNonFinite(Table({"x"})).empty());
}

TEST(FiniteCheck, NamesTheNestedKeysOfNonFiniteNumbers) {
    nlohmann::json j = {{"peak", 1.5},
                        {"range", {{"mean", NAN}, {"std", 0.1}}},
                        {"span", {0.0, INFINITY}},
                        {"name", "x"},
                        {"missing", nullptr}};
    EXPECT_EQ(findNonFinite(j), (std::vector<std::string>{"missing", "range.mean", "span[1]"}));
    EXPECT_EQ(findNonFinite(j, false), (std::vector<std::string>{"range.mean", "span[1]"}));
    // NaN as nlohmann writes and reads it back: null
    EXPECT_EQ(findNonFinite(nlohmann::json::parse(j.dump())),
              (std::vector<std::string>{"missing", "range.mean", "span[1]"}));
}
