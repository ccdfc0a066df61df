#include <gtest/gtest.h>

#include "core/CoreTestUtil.h"
#include "handexo/base/Component.h"

using namespace handexo;

TEST(Component, DanglingReferenceSuggestsTheClosestName) {
    const auto r = test::coreRegistry();
    const std::string xml = test::modelXml(
        "<Body name=\"metacarpal\" mass=\"1\" inertia=\"1 1 1 0 0 0\"/>\n"
        "<WeldJoint name=\"w\" parent=\"ground\" child=\"metacarpel\"/>");
    const std::string message =
        test::inputErrorOf([&] { Model m(readModelString(xml, r, "m.xml"), r); });
    EXPECT_NE(message.find("m.xml:3: error: WeldJoint 'w': child 'metacarpel' names no Body; did "
                           "you mean 'metacarpal'?"),
              std::string::npos)
        << message;
}

TEST(Component, ReferenceToAComponentOfTheWrongKindSaysWhatItIs) {
    const auto r = test::coreRegistry();
    const std::string xml = test::modelXml(
        "<Body name=\"b\" mass=\"1\" inertia=\"1 1 1 0 0 0\"/>\n"
        "<WeldJoint name=\"w\" parent=\"ground\" child=\"b\"/>\n"
        "<Marker name=\"m\" body=\"w\"/>");
    const std::string message =
        test::inputErrorOf([&] { Model m(readModelString(xml, r, "m.xml"), r); });
    EXPECT_NE(message.find("Marker 'm': body 'w' names no Body ('w' is a WeldJoint)"),
              std::string::npos)
        << message;
}

TEST(ComponentKind, HasReadableNames) {
    EXPECT_EQ(toString(ComponentKind::Muscle), "muscle");
    EXPECT_EQ(toString(ComponentKind::Joint), "joint");
}
