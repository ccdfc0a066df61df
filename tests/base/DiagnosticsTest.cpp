#include <gtest/gtest.h>

#include "handexo/base/Diagnostics.h"

using namespace handexo;

TEST(Diagnostics, FormatsFileLineComponentAndMessage) {
    Diagnostic d;
    d.where = {"hand.xml", 42};
    d.componentType = "HillMuscle";
    d.componentName = "FDP";
    d.message = "optimal_fiber_length must be > 0 m";
    EXPECT_EQ(d.str(), "hand.xml:42: error: HillMuscle 'FDP': optimal_fiber_length must be > 0 m");
    d.componentType = d.componentName = "";
    d.message = "malformed XML";
    EXPECT_EQ(d.str(), "hand.xml:42: error: malformed XML");
}

TEST(Diagnostics, CollectsUpToTheLimitAndThrowsThemAll) {
    Diagnostics d(2);
    d.error({"a.xml", 1}, "Body", "x", "first");
    d.error({"a.xml", 2}, "Body", "y", "second");
    d.error({"a.xml", 3}, "Body", "z", "third");
    EXPECT_EQ(d.errors().size(), 2u);
    try {
        d.throwIfErrors();
        FAIL() << "expected InputError";
    } catch (const InputError& e) {
        EXPECT_EQ(e.diagnostics().size(), 2u);
        EXPECT_STREQ(e.what(), "a.xml:1: error: Body 'x': first\na.xml:2: error: Body 'y': second");
    }
}

TEST(Diagnostics, NoErrorsNoThrow) {
    EXPECT_NO_THROW(Diagnostics().throwIfErrors());
}

TEST(ClosestName, FindsTyposAndRejectsUnrelatedWords) {
    EXPECT_EQ(closestName("Bdy", {"Body", "PinJoint", "Marker"}), "Body");
    EXPECT_EQ(closestName("pinjoint", {"Body", "PinJoint"}), "PinJoint");
    EXPECT_EQ(closestName("locaton_in_parent", {"location_in_parent", "axis"}),
              "location_in_parent");
    EXPECT_EQ(closestName("zebra", {"Body", "PinJoint"}), "");
}
