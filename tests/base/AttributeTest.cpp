#include <gtest/gtest.h>

#include <cmath>

#include "handexo/base/Attribute.h"

using namespace handexo;

namespace {
struct Sample : Record {
    double mass = 1;
    double angle = 0;
    int count = 3;
    bool flag = false;
    std::string choice = "a";
    Vec3 point{0, 0, 0};
    Vec3 axis{0, 0, 1};
};

std::shared_ptr<AttributeTable> sampleTable() {
    auto t = AttributeTable::forRecord<Sample>();
    t->real("mass", &Sample::mass).unit("kg").bounds(Bounds::positive());
    t->angle("angle", &Sample::angle).bounds(Bounds::closed(-M_PI / 2, M_PI / 2));
    t->integer("count", &Sample::count).bounds(Bounds::nonNegative());
    t->boolean("flag", &Sample::flag);
    t->text("choice", &Sample::choice).choices({"a", "b"});
    t->vec3("point", &Sample::point).unit("m").bounds(Bounds::within(100));
    t->direction("axis", &Sample::axis);
    return t;
}

std::string parseError(const char* name, const std::string& text, bool degrees = false) {
    auto t = sampleTable();
    Sample s;
    std::string why;
    EXPECT_FALSE(t->find(name)->parse(s, text, degrees, why)) << name << "=" << text;
    return why;
}
}  // namespace

TEST(Attribute, ParsesEachTypeAndFormatsExactly) {
    auto t = sampleTable();
    Sample s;
    std::string why;
    ASSERT_TRUE(t->find("mass")->parse(s, "0.1", false, why)) << why;
    ASSERT_TRUE(t->find("angle")->parse(s, "30", true, why)) << why;
    ASSERT_TRUE(t->find("count")->parse(s, "7", false, why)) << why;
    ASSERT_TRUE(t->find("flag")->parse(s, "true", false, why)) << why;
    ASSERT_TRUE(t->find("point")->parse(s, "1, 2.5 -3e-3", false, why)) << why;
    EXPECT_EQ(s.mass, 0.1);
    EXPECT_NEAR(s.angle, M_PI / 6, 1e-15);
    EXPECT_EQ(s.count, 7);
    EXPECT_TRUE(s.flag);
    EXPECT_EQ(s.point, (Vec3{1, 2.5, -3e-3}));
    // formatting reads back bit for bit
    Sample back;
    for (const char* name : {"mass", "angle", "point"})
        ASSERT_TRUE(t->find(name)->parse(back, t->find(name)->format(s), false, why));
    EXPECT_EQ(back.mass, s.mass);
    EXPECT_EQ(back.angle, s.angle);
    EXPECT_EQ(back.point, s.point);
}

TEST(Attribute, RejectsBadValuesSayingWhatWasExpected) {
    EXPECT_EQ(parseError("mass", "heavy"), "'heavy' is not a number");
    EXPECT_EQ(parseError("mass", "nan"), "'nan' is not a finite number");
    EXPECT_EQ(parseError("mass", "inf"), "'inf' is not a finite number");
    EXPECT_EQ(parseError("mass", "-1"), "must be > 0 kg (got -1)");
    EXPECT_EQ(parseError("mass", "1 2"), "expected 1 number");
    EXPECT_EQ(parseError("mass", ""), "expected a number, got an empty value");
    EXPECT_EQ(parseError("angle", "100", true), "must be in [-90, 90] deg (got 100)");
    EXPECT_EQ(parseError("count", "2.5"),
              "expected a whole number (at most 2147483647 in magnitude)");
    // beyond int: refused before any conversion (converting 1e300 to an integer is undefined)
    EXPECT_EQ(parseError("count", "1e300"),
              "expected a whole number (at most 2147483647 in magnitude)");
    EXPECT_EQ(parseError("count", "3e9"),
              "expected a whole number (at most 2147483647 in magnitude)");
    EXPECT_EQ(parseError("flag", "yes"), "expected true or false");
    EXPECT_EQ(parseError("choice", "c"), "'c' is not one of: a b");
    EXPECT_EQ(parseError("point", "1 2"), "expected 3 numbers");
    EXPECT_EQ(parseError("axis", "0 0 0"), "must be a non-zero direction (got a zero-length axis)");
}

TEST(Attribute, AVectorsBoundsHoldForEachOfItsNumbers) {
    EXPECT_EQ(parseError("point", "1 1e300 0"),
              "numbers must each be in [-100, 100] m (number 2 is 1e+300)");
    // a direction's numbers stay where their squares are finite
    EXPECT_EQ(parseError("axis", "1e300 0 0"),
              "numbers must each be in [-1e+06, 1e+06] (number 1 is 1e+300)");
    auto t = sampleTable();
    EXPECT_EQ(t->find("point")->width(), 3);
    EXPECT_EQ(t->find("mass")->width(), 1);
    EXPECT_EQ(t->find("choice")->width(), 0);
}

TEST(Attribute, DefaultsComeFromTheDefaultConstructedRecord) {
    auto t = sampleTable();
    EXPECT_EQ(t->defaultText(*t->find("mass")), "1");
    EXPECT_EQ(t->defaultText(*t->find("axis")), "0 0 1");
    EXPECT_EQ(t->defaultText(*t->find("choice")), "a");
}

TEST(Bounds, DescribesAndContains) {
    EXPECT_EQ(Bounds::positive().describe("kg"), "> 0 kg");
    EXPECT_EQ(Bounds::nonNegative().describe(""), ">= 0");
    EXPECT_EQ(Bounds::closed(0, 1).describe(""), "in [0, 1]");
    EXPECT_FALSE(Bounds::positive().contains(0));
    EXPECT_TRUE(Bounds::nonNegative().contains(0));
    EXPECT_TRUE(Bounds::any().unbounded());
    // 0 as "off" besides an interval (a fixed step of 0 is error control)
    const Bounds step = Bounds::zeroOr(1e-6, 10);
    EXPECT_EQ(step.describe("s"), "0 or in [1e-06, 10] s");
    EXPECT_TRUE(step.contains(0));
    EXPECT_FALSE(step.contains(1e-12));
    EXPECT_TRUE(step.contains(1e-3));
    EXPECT_FALSE(step.unbounded());
    EXPECT_EQ(Bounds({0, 1, false, false}).describe(""), "in (0, 1)");
}
