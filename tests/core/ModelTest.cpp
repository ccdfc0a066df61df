#include <gtest/gtest.h>

#include "CoreTestUtil.h"
#include "handexo/core/Body.h"
#include "handexo/core/Model.h"
#include "handexo/core/PinJoint.h"
#include "handexo/core/SystemBuilder.h"

using namespace handexo;

namespace {
const char* kChain =
    "<Body name=\"b1\" mass=\"1\" center_of_mass=\"0 -0.1 0\" inertia=\"1e-3 1e-3 1e-3 0 0 0\"/>\n"
    "<Body name=\"b2\" mass=\"1\" center_of_mass=\"0 -0.1 0\" inertia=\"1e-3 1e-3 1e-3 0 0 0\"/>\n"
    "<PinJoint name=\"j2\" parent=\"b1\" child=\"b2\" location_in_parent=\"0 -0.2 0\"/>\n"
    "<PinJoint name=\"j1\" parent=\"ground\" child=\"b1\" default_value=\"0.2\"/>";
}

TEST(Model, BuildsJointsInTreeOrderWhateverTheFileOrder) {
    const auto r = test::coreRegistry();
    Model m(readModelString(test::modelXml(kChain), r), r);
    EXPECT_EQ(m.initialState().getNQ(), 2);
    EXPECT_EQ(m.matter().getNumBodies(), 3);  // with ground
    const SimTK::QIndex q1 = m.built().qIndex(m.initialState(), "j1");
    EXPECT_DOUBLE_EQ(m.initialState().getQ()[q1], 0.2);
    EXPECT_NE(m.findComponentAs<PinJoint>("j2"), nullptr);
    EXPECT_EQ(m.componentsOf<Body>().size(), 2u);
}

TEST(Model, EachRunGetsItsOwnState) {
    const auto r = test::coreRegistry();
    Model m(readModelString(test::modelXml(kChain), r), r);
    SimTK::State a = m.initialState();
    a.updQ()[0] = 1.0;
    EXPECT_DOUBLE_EQ(m.initialState().getQ()[0], 0.2);
}

TEST(Model, ReportsBodiesWithoutAJointAndDisconnectedChains) {
    const auto r = test::coreRegistry();
    const std::string loose = test::modelXml("<Body name=\"lonely\" mass=\"1\"/>");
    EXPECT_NE(test::inputErrorOf([&] {
                  Model m(readModelString(loose, r, "m.xml"), r);
              }).find("m.xml:2: error: Body 'lonely': no joint names this body as its child"),
              std::string::npos);
    // a two-body loop that never reaches ground
    const std::string loop = test::modelXml(
        "<Body name=\"a\" mass=\"1\"/>\n<Body name=\"b\" mass=\"1\"/>\n"
        "<PinJoint name=\"ab\" parent=\"a\" child=\"b\"/>\n"
        "<PinJoint name=\"ba\" parent=\"b\" child=\"a\"/>");
    const std::string message =
        test::inputErrorOf([&] { Model m(readModelString(loop, r, "m.xml"), r); });
    EXPECT_NE(message.find("PinJoint 'ab': body 'a' is not connected to ground"), std::string::npos)
        << message;
}

TEST(Model, ReportsTwoJointsForOneChild) {
    const auto r = test::coreRegistry();
    const std::string xml = test::modelXml(
        "<Body name=\"a\" mass=\"1\"/>\n"
        "<PinJoint name=\"j1\" parent=\"ground\" child=\"a\"/>\n"
        "<WeldJoint name=\"j2\" parent=\"ground\" child=\"a\"/>");
    EXPECT_NE(test::inputErrorOf([&] { Model m(readModelString(xml, r, "m.xml"), r); })
                  .find("m.xml:4: error: WeldJoint 'j2': body 'a' is already the child of "
                        "PinJoint 'j1'"),
              std::string::npos);
}

TEST(Model, ChecksBoundsOfSpecsBuiltInCode) {
    const auto r = test::coreRegistry();
    ModelSpec spec;
    BodySpec b;
    b.name = "b";
    b.mass = -1;
    spec.add(b);
    EXPECT_NE(test::inputErrorOf([&] {
                  Model m(spec, r);
              }).find("Body 'b': mass must be 0 or in [1e-09, 10000] kg"),
              std::string::npos);
}

TEST(Model, ReservedAndMissingNames) {
    const auto r = test::coreRegistry();
    ModelSpec spec;
    BodySpec b;
    b.name = "ground";
    b.mass = 1;
    spec.add(b);
    EXPECT_NE(test::inputErrorOf([&] { Model m(spec, r); }).find("'ground' is a reserved name"),
              std::string::npos);
}
