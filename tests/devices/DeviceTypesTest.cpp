// Round trip of every registered device type: spec -> XML -> spec gives the same spec.

#include <gtest/gtest.h>

#include <set>

#include "DeviceTestUtil.h"
#include "handexo/devices/DeviceTypes.h"

using namespace handexo;

TEST(DeviceTypes, EveryTypeRoundTripsThroughXml) {
    const auto r = test::deviceRegistry();
    const std::string xml = test::threeGears(
        "<Motor name=\"motor\" coordinate=\"motor_angle\" damping=\"0.013\" "
        "coulomb_friction=\"0.002\" torque_limit=\"3.0\"/>\n"
        "<RingBushing name=\"ring\" ring_body=\"index_part\" finger_body=\"thumb_part\" "
        "ring_location=\"0.03 0.005 -0.0146\" ring_orientation_deg=\"0 -10 10.14\" "
        "stiffness=\"400 9000 11000\" damping=\"70 190 210\"/>\n"
        "<LoadCell name=\"cell\" bushing=\"ring\" orientation_deg=\"180 0 0\" bias=\"0 0 0.1\" "
        "noise=\"0.01 0.01 0.02\" seed=\"42\" sample_rate=\"200\"/>");
    const ModelSpec spec = readModelString(xml, r, "devices.xml");
    const ModelSpec back = readModelString(writeModelXml(spec, r), r, "back.xml");
    ASSERT_EQ(back.size(), spec.size());
    std::set<std::string> covered;
    for (std::size_t i = 0; i < spec.size(); ++i) {
        EXPECT_TRUE(sameSpec(r, spec.at(i), back.at(i))) << spec.at(i).name;
        covered.insert(spec.at(i).typeName());
    }
    for (const char* type : {"GearTrain", "Motor", "RingBushing", "LoadCell"})
        EXPECT_TRUE(covered.count(type)) << type;
}
