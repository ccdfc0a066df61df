#include <gtest/gtest.h>

#include "core/CoreTestUtil.h"
#include "handexo/base/Registry.h"
#include "handexo/core/Body.h"
#include "handexo/core/CoreTypes.h"
#include "handexo/core/PinJoint.h"

using namespace handexo;

TEST(Registry, FindsRegisteredTypesAndRefusesDuplicates) {
    auto r = test::coreRegistry();
    ASSERT_NE(r.find("Body"), nullptr);
    EXPECT_EQ(r.find("Bodyy"), nullptr);
    EXPECT_THROW(r.get("Bodyy"), std::logic_error);
    EXPECT_THROW(registerCoreTypes(r), std::logic_error);
    EXPECT_EQ(r.get("PinJoint").makeSpec()->typeName(), "PinJoint");
}

TEST(Registry, SetAttributeEditsASpecByName) {
    const auto r = test::coreRegistry();
    PinJointSpec pin;
    pin.name = "mcp";
    setAttribute(r, pin, "default_value_deg", "25");
    EXPECT_NEAR(pin.default_value, 25 * M_PI / 180, 1e-15);
    setAttribute(r, pin, "axis", "1 0 0");
    EXPECT_EQ(pin.axis, (Vec3{1, 0, 0}));
}

TEST(Registry, SetAttributeRejectsUnknownNamesAndBadValues) {
    const auto r = test::coreRegistry();
    BodySpec body;
    body.name = "b";
    EXPECT_EQ(test::inputErrorOf([&] { setAttribute(r, body, "mas", "1"); }),
              "error: Body 'b': has no attribute 'mas'; did you mean 'mass'?");
    EXPECT_EQ(test::inputErrorOf([&] { setAttribute(r, body, "mass", "-2"); }),
              "error: Body 'b': mass must be 0 or in [1e-09, 10000] kg (got -2)");
    // only angles take _deg
    EXPECT_NE(test::inputErrorOf([&] { setAttribute(r, body, "mass_deg", "1"); }), "");
}

TEST(Registry, SameSpecComparesEveryAttribute) {
    const auto r = test::coreRegistry();
    BodySpec a;
    a.name = "b";
    a.mass = 1;
    BodySpec b = a;
    EXPECT_TRUE(sameSpec(r, a, b));
    b.inertia[5] = 1e-12;
    EXPECT_FALSE(sameSpec(r, a, b));
}
