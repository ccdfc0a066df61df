// The outputs of a built model, by path: bodies, markers and coordinates (geared followers
// included) against the model's own geometry.

#include <Simbody.h>
#include <gtest/gtest.h>

#include "CoreTestUtil.h"
#include "handexo/core/ModelOutputs.h"
#include "handexo/core/SystemBuilder.h"

using namespace handexo;

namespace {
// a pendulum on a pin about z, its bob 0.5 m down, and a marker on it
const char* kPendulum =
    "<Body name=\"bob\" mass=\"1\" center_of_mass=\"0 -0.5 0\" inertia=\"1e-3 1e-3 1e-3 0 0 0\"/>\n"
    "<PinJoint name=\"swing\" parent=\"ground\" child=\"bob\" axis=\"0 0 1\" "
    "location_in_parent=\"0 1 0\" coordinate=\"phi\"/>\n"
    "<Marker name=\"tip\" body=\"bob\" location=\"0 -0.5 0\"/>";

double value(const BoundOutput& b, const SimTK::State& s) {
    double x;
    b.calc(s, &x);
    return x;
}
}  // namespace

TEST(ModelOutputs, BodiesMarkersAndCoordinatesAtAState) {
    const auto r = test::coreRegistry();
    Model m(readModelString(test::modelXml(kPendulum), r), r);
    SimTK::State s = m.initialState();
    const double phi = 0.3, rate = -2.0;
    s.updQ()[0] = phi;
    s.updU()[0] = rate;
    m.system().realize(s, SimTK::Stage::Velocity);
    const SourceLocation here;
    EXPECT_EQ(value(bindOutput(m, "phi.value", here, "", ""), s), phi);
    EXPECT_EQ(value(bindOutput(m, "phi.speed", here, "", ""), s), rate);
    // the body origin sits on the pin; its orientation is phi about z
    double p[3], q[4], tip[3];
    bindOutput(m, "bob.position", here, "", "").calc(s, p);
    bindOutput(m, "bob.orientation", here, "", "").calc(s, q);
    bindOutput(m, "tip.position", here, "", "").calc(s, tip);
    EXPECT_NEAR(p[1], 1.0, 1e-15);
    EXPECT_NEAR(q[0], std::cos(phi / 2), 1e-15);
    EXPECT_NEAR(q[3], std::sin(phi / 2), 1e-15);
    EXPECT_NEAR(q[1], 0, 1e-15);
    EXPECT_NEAR(tip[0], 0.5 * std::sin(phi), 1e-15);
    EXPECT_NEAR(tip[1], 1 - 0.5 * std::cos(phi), 1e-15);
    const SimTK::Vec3 station = m.built().calcStationLocation(s, "tip");
    for (int i = 0; i < 3; ++i) EXPECT_EQ(tip[i], station[i]);
}

TEST(ModelOutputs, EveryComponentOrCoordinateOwnsItsOutputs) {
    const auto r = test::coreRegistry();
    Model m(readModelString(test::modelXml(kPendulum), r), r);
    std::vector<std::string> paths;
    for (const auto& b : bindAllOutputs(m)) paths.push_back(b.path());
    EXPECT_EQ(paths, (std::vector<std::string>{"bob.position", "bob.orientation", "phi.value",
                                               "phi.speed", "tip.position"}));
    EXPECT_EQ(bindOutputsOf(m, "phi").size(), 2u);
    EXPECT_TRUE(bindOutputsOf(m, "nobody").empty());
}

TEST(ModelOutputs, AnUnknownPathNamesTheClosest) {
    const auto r = test::coreRegistry();
    Model m(readModelString(test::modelXml(kPendulum), r), r);
    EXPECT_EQ(test::inputErrorOf([&] {
                  bindOutput(m, "bob.positon", {"s.xml", 7}, "Report", "report");
              }),
              "s.xml:7: error: Report 'report': no output 'bob.positon'; did you mean "
              "'bob.position'? (handexo validate FILE --json lists them)");
    EXPECT_NE(test::inputErrorOf([&] {
                  bindOutput(m, "phi", {}, "", "");
              }).find("expected COMPONENT.OUTPUT"),
              std::string::npos);
}
