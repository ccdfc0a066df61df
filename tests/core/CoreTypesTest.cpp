// Round trip of every registered core type: spec -> XML -> spec gives the same spec.

#include <gtest/gtest.h>

#include <set>

#include "CoreTestUtil.h"
#include "handexo/core/Body.h"
#include "handexo/core/CoordinateSpringDamper.h"
#include "handexo/core/Gravity.h"
#include "handexo/core/Marker.h"
#include "handexo/core/PinJoint.h"
#include "handexo/core/TwoAxisJoint.h"
#include "handexo/core/WeldJoint.h"

using namespace handexo;

TEST(CoreTypes, RegistersEveryCoreType) {
    const auto r = test::coreRegistry();
    EXPECT_EQ(r.tags(),
              (std::vector<std::string>{"Body", "CoordinateSpringDamper", "Gravity", "Marker",
                                        "PinJoint", "TwoAxisJoint", "WeldJoint"}));
}

TEST(CoreTypes, EveryTypeRoundTripsThroughXml) {
    const auto r = test::coreRegistry();
    ModelSpec spec;
    BodySpec body;
    body.name = "b";
    body.mass = 0.0155;
    body.center_of_mass = {0.1 / 3, -0.02, 1e-17};
    body.inertia = {6.48e-7, 2.86e-6, 2.83e-6, 1e-8, -2e-9, 3e-9};
    spec.add(body);
    PinJointSpec pin;
    pin.name = "p";
    pin.parent = "ground";
    pin.child = "b";
    pin.axis = {0.99750615, -0.03949601, 0.05849401};
    pin.orientation_in_parent = {0.1, 0.2, M_PI / 7};
    pin.range_min = 0;
    pin.range_max = M_PI / 2;
    pin.default_value = 0.3;
    pin.coordinate = "mcp_flexion";
    spec.add(pin);
    TwoAxisJointSpec two;
    two.name = "t";
    two.parent = "b";
    two.child = "c";
    two.first_axis = {1, 0, 0};
    two.second_axis = {0, 0.1, 1};
    two.second_default_value = -0.1;
    two.location_in_parent = {0.0035, -0.028243, 0.00362};
    spec.add(two);
    WeldJointSpec weld;
    weld.name = "w";
    weld.parent = "c";
    weld.child = "d";
    weld.location_in_child = {1, 2, 3};
    spec.add(weld);
    MarkerSpec marker;
    marker.name = "m";
    marker.body = "b";
    marker.location = {-1e-3, 2e-3, 3.3e-3};
    spec.add(marker);
    CoordinateSpringDamperSpec passive;
    passive.name = "passive";
    passive.coordinate = "mcp_flexion";
    passive.stiffness = 0.05;
    passive.damping = 0.002;
    passive.rest_value = 0.1;
    spec.add(passive);
    GravitySpec gravity;
    gravity.name = "g";
    gravity.acceleration = {-9.80665, 0, 0};
    spec.add(gravity);

    const std::string xml = writeModelXml(spec, r);
    ModelSpec back = readModelString(xml, r, "roundtrip.xml");
    ASSERT_EQ(back.size(), spec.size());
    std::set<std::string> covered;
    for (std::size_t i = 0; i < spec.size(); ++i) {
        EXPECT_TRUE(sameSpec(r, spec.at(i), back.at(i))) << spec.at(i).name << "\n" << xml;
        covered.insert(spec.at(i).typeName());
    }
    EXPECT_EQ(covered.size(), r.tags().size())
        << "a registered type is missing from the round trip";
    // and a changed value is noticed
    static_cast<PinJointSpec&>(*back.upd("p")).default_value = 0.31;
    EXPECT_FALSE(sameSpec(r, spec.at(1), back.at(1)));
}
