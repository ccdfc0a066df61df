#include <Simbody.h>
#include <gtest/gtest.h>

#include <algorithm>

#include "ViewerTestUtil.h"
#include "handexo/viewer/SceneShapes.h"

using namespace handexo;

namespace {

Model build(const std::string& elements) {
    return Model(readModelString(test::modelXml(elements), test::viewerRegistry(), "s.xml"),
                 test::viewerRegistry());
}

std::vector<SceneShape> on(const std::vector<SceneShape>& shapes, const std::string& body) {
    std::vector<SceneShape> out;
    for (const auto& s : shapes)
        if (s.body == body) out.push_back(s);
    return out;
}

SimTK::Rotation rotationOf(const SceneShape& s) {
    const auto& q = s.quaternion;
    return SimTK::Rotation(SimTK::Quaternion(q[3], q[0], q[1], q[2]));
}

// the shape frame's z axis in the body frame
SimTK::Vec3 zAxis(const SceneShape& s) {
    return rotationOf(s).z();
}

void expectNear(const SimTK::Vec3& a, const Vec3& b, double tolerance, const std::string& what) {
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(a[i], b[i], tolerance) << what << " [" << i << "]";
}

// a chain ground - a - b and a gear pair on a welded base, in one model
const std::string kChain =
    "<Body name=\"a\" mass=\"0.0155\" center_of_mass=\"0 -0.02 0\" inertia=\"2e-6 5e-7 2e-6 0 0 "
    "0\"/>\n"
    "<PinJoint name=\"ja\" parent=\"ground\" child=\"a\" axis=\"1 0 0\" coordinate=\"qa\"/>\n"
    "<Body name=\"b\" mass=\"0.007\" center_of_mass=\"0 -0.01 0\" inertia=\"5e-7 2e-7 5e-7 0 0 "
    "0\"/>\n"
    "<PinJoint name=\"jb\" parent=\"a\" child=\"b\" axis=\"1 0 0\" location_in_parent=\"0 -0.04 0\""
    " coordinate=\"qb\"/>\n"
    "<Marker name=\"tip\" body=\"b\" location=\"0 -0.025 0\"/>\n"
    "<Body name=\"link\" mass=\"0\"/>\n"
    "<PinJoint name=\"jl\" parent=\"b\" child=\"link\" axis=\"1 0 0\" coordinate=\"ql\"/>\n";

}  // namespace

TEST(SceneShapes, TheInertiaBoxHasTheBodysMassAndMoments) {
    // a uniform 30 x 20 x 10 mm box of 6 g, turned: its moments give back its edges
    const double m = 0.006, a = 0.03, b = 0.02, c = 0.01;
    const SimTK::Rotation R(0.4, SimTK::XAxis);
    SimTK::Mat33 principal(0);
    principal.updDiag() = SimTK::Vec3(m * (b * b + c * c) / 12, m * (a * a + c * c) / 12,
                                      m * (a * a + b * b) / 12);
    const SimTK::Mat33 I = R * principal * ~R;
    const SceneShape box = inertiaBox(m, {0.001, 0.002, 0.003},
                                      {I(0, 0), I(1, 1), I(2, 2), I(0, 1), I(0, 2), I(1, 2)});
    EXPECT_EQ(box.shape, "box");
    EXPECT_EQ(box.position, (Vec3{0.001, 0.002, 0.003}));
    // each edge along the body axis it was along
    const SimTK::Rotation R_BS = rotationOf(box);
    for (int i = 0; i < 3; ++i) {
        const SimTK::Vec3 edge =
            R_BS * SimTK::Vec3(i == 0 ? box.size[0] : 0, i == 1 ? box.size[1] : 0,
                               i == 2 ? box.size[2] : 0);
        const SimTK::Vec3 inOriginal = ~R * edge;
        const double length =
            std::max({std::abs(inOriginal[0]), std::abs(inOriginal[1]), std::abs(inOriginal[2])});
        EXPECT_NEAR(length, edge.norm(), 1e-12);  // along one axis of the original box
    }
    std::vector<double> edges(box.size.begin(), box.size.end());
    std::sort(edges.begin(), edges.end());
    EXPECT_NEAR(edges[0], c, 1e-12);
    EXPECT_NEAR(edges[1], b, 1e-12);
    EXPECT_NEAR(edges[2], a, 1e-12);
    EXPECT_EQ(inertiaBox(0, {0, 0, 0}, {0, 0, 0, 0, 0, 0}).size, (Vec3{0, 0, 0}));
}

TEST(SceneShapes, BonesAreCapsulesBetweenJointCentresHoldingTheirMass) {
    const Model model = build(kChain);
    const auto shapes = calcSceneShapes(model);
    const auto a = on(shapes, "a"), b = on(shapes, "b");
    ASSERT_EQ(a.size(), 1u);
    // b: to its tip marker only (the link's joint sits on b's own joint centre)
    ASSERT_EQ(b.size(), 1u);
    EXPECT_NEAR(b[0].length, 0.025, 1e-15);
    EXPECT_EQ(a[0].shape, "capsule");
    EXPECT_EQ(a[0].origin, "default of Body 'a'");
    expectNear(SimTK::Vec3(0, -0.02, 0), a[0].position, 1e-15, "a's centre");
    EXPECT_NEAR(a[0].length, 0.04, 1e-15);
    EXPECT_NEAR(std::abs(zAxis(a[0])[1]), 1, 1e-15);
    // its volume at 1100 kg/m^3 holds its mass
    EXPECT_NEAR(1100 * SimTK::Pi * a[0].radius * a[0].radius * a[0].length, 0.0155, 1e-12);
    EXPECT_TRUE(on(shapes, "link").empty());  // massless: not drawn
}

TEST(SceneShapes, GearsArePitchRadiusCylindersOnTheirPins) {
    for (const char* ratio : {"-1", "-2"}) {
        const Model model = build(
            "<Body name=\"base\" mass=\"0.1\" inertia=\"6.6e-5 8.4e-5 6.9e-5 0 0 0\"/>\n"
            "<WeldJoint name=\"mount\" parent=\"ground\" child=\"base\"/>\n"
            "<Body name=\"g1\" mass=\"0.005\" inertia=\"4.5e-8 9e-8 4.5e-8 0 0 0\"/>\n"
            "<PinJoint name=\"p1\" parent=\"base\" child=\"g1\" axis=\"0 -1 0\""
            " location_in_parent=\"-0.006 0 0\" coordinate=\"q1\"/>\n"
            "<Body name=\"g2\" mass=\"0.03\" center_of_mass=\"0.03 0 0\""
            " inertia=\"6.1e-6 5.6e-5 5.6e-5 0 0 0\"/>\n"
            "<PinJoint name=\"p2\" parent=\"base\" child=\"g2\" axis=\"0 -1 0\""
            " location_in_parent=\"0.006 0 0\" coordinate=\"q2\"/>\n"
            "<GearTrain name=\"gears\" form=\"reduced\">\n"
            "  <Mesh driver=\"q1\" driven=\"q2\" ratio=\"" +
            std::string(ratio) + "\"/>\n</GearTrain>");
        const auto shapes = calcSceneShapes(model);
        const double k = std::abs(std::stod(ratio));
        for (const auto& [body, radius] : std::vector<std::pair<std::string, double>>{
                 {"g1", 0.012 * k / (1 + k)}, {"g2", 0.012 / (1 + k)}}) {
            const auto s = on(shapes, body);
            // the part's inertia box, then its gear
            ASSERT_EQ(s.size(), 2u) << body;
            EXPECT_EQ(s[0].shape, "box");
            EXPECT_EQ(s[1].shape, "cylinder");
            EXPECT_EQ(s[1].origin, "GearTrain 'gears'");
            EXPECT_NEAR(s[1].radius, radius, 1e-15) << body << " ratio " << ratio;
            EXPECT_NEAR(std::abs(zAxis(s[1])[1]), 1, 1e-15);  // on the pin's axis
            expectNear(SimTK::Vec3(0), s[1].position, 0, body);
        }
        // the carrier is a device part too
        ASSERT_EQ(on(shapes, "base").size(), 1u);
        EXPECT_EQ(on(shapes, "base")[0].shape, "box");
    }
}

TEST(SceneShapes, RingsAreToriAroundTheirFrameAndTheLoadCellABoxBesideThem) {
    const Model model = build(
        kChain +
        "<Body name=\"part\" mass=\"0.03\" inertia=\"6e-6 5e-5 5e-5 0 0 0\"/>\n"
        "<WeldJoint name=\"w\" parent=\"ground\" child=\"part\" location_in_parent=\"0 0 0.02\"/>\n"
        "<RingBushing name=\"ring\" ring_body=\"part\" finger_body=\"a\""
        " ring_location=\"0 -0.03 -0.02\" ring_orientation_deg=\"0 0 -90\"/>\n"
        "<LoadCell name=\"cell\" bushing=\"ring\" orientation_deg=\"180 0 0\"/>\n");
    const auto shapes = calcSceneShapes(model);
    const auto part = on(shapes, "part");
    ASSERT_EQ(part.size(), 3u);  // the inertia box (a ring body is a device part), ring, cell
    const SceneShape& torus = part[1];
    EXPECT_EQ(torus.shape, "torus");
    EXPECT_EQ(torus.origin, "RingBushing 'ring'");
    expectNear(SimTK::Vec3(0, -0.03, -0.02), torus.position, 1e-15, "ring centre");
    // around F's x, which the -90 deg turn about z lays along -y of the part: the finger's axis
    expectNear(zAxis(torus), {0, -1, 0}, 1e-15, "ring axis");
    // it fits the finger's capsule with its tube
    EXPECT_NEAR(torus.radius, on(shapes, "a")[0].radius + torus.tubeRadius, 1e-15);
    const SceneShape& cell = part[2];
    EXPECT_EQ(cell.origin, "LoadCell 'cell'");
    EXPECT_EQ(cell.shape, "box");
    // on the sensor's -z, which is the ring frame's +z (turned 180 deg about x): the part's +z
    const double offset = torus.radius + torus.tubeRadius + cell.size[2] / 2;
    expectNear(SimTK::Vec3(0, -0.03, -0.02 + offset), cell.position, 1e-15, "cell");
}

TEST(SceneShapes, GeometryElementsAreDrawnInsteadOfTheDefault) {
    const Model model = build(
        "<Body name=\"a\" mass=\"0.01\" inertia=\"1e-6 1e-6 1e-6 0 0 0\">\n"
        "  <Geometry shape=\"capsule\" from=\"0 0 0\" to=\"0.03 -0.04 0\" radius=\"0.004\""
        " color=\"0.1 0.2 0.3\" opacity=\"0.5\"/>\n"
        "  <Geometry shape=\"box\" location=\"0 0 0.01\" orientation_deg=\"0 0 90\" size=\"0.01 "
        "0.02 0.03\"/>\n"
        "</Body>\n"
        "<PinJoint name=\"ja\" parent=\"ground\" child=\"a\" axis=\"1 0 0\"/>\n");
    const auto shapes = calcSceneShapes(model);
    ASSERT_EQ(shapes.size(), 2u);
    EXPECT_EQ(shapes[0].origin, "Body 'a'");
    expectNear(SimTK::Vec3(0.015, -0.02, 0), shapes[0].position, 1e-15, "capsule centre");
    EXPECT_NEAR(shapes[0].length, 0.05, 1e-15);
    expectNear(zAxis(shapes[0]), {0.6, -0.8, 0}, 1e-15, "capsule axis");
    EXPECT_EQ(shapes[0].color, (Vec3{0.1, 0.2, 0.3}));
    EXPECT_EQ(shapes[0].opacity, 0.5);
    expectNear(rotationOf(shapes[1]).x(), {0, 1, 0}, 1e-15, "box x");
    EXPECT_EQ(shapes[1].size, (Vec3{0.01, 0.02, 0.03}));
}
