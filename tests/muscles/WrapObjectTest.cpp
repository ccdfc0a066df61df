// The four wrap object elements: their attributes, checks at the element's line, body look-up,
// frame and outputs.

#include <gtest/gtest.h>

#include "MuscleTestSupport.h"
#include "TestSupport.h"
#include "handexo/core/ModelOutputs.h"
#include "handexo/muscles/WrapObjectTypes.h"

namespace handexo {
namespace {

const char* kArm = R"(<handexo version="1">
  <Body name="arm" mass="1" inertia="0.01 0.01 0.01 0 0 0"/>
  <PinJoint name="elbow" parent="ground" child="arm" axis="0 0 1" coordinate="q"/>
)";

std::string withArm(const std::string& elements) {
    return std::string(kArm) + elements + "\n</handexo>\n";
}

std::string buildError(const std::string& xml) {
    const Registry r = test::muscleRegistry();
    return test::inputErrorOf([&] { test::buildModel(xml, r, "wrap.xml"); });
}

TEST(WrapObject, FourTypesAreRegisteredWithUnitsAndBounds) {
    const Registry r = test::muscleRegistry();
    for (const char* type : {"WrapSphere", "WrapCylinder", "WrapEllipsoid", "WrapTorus"}) {
        const AttributeTable& t = *r.get(type).attributes;
        EXPECT_EQ(t.find("translation")->unitName(), "m") << type;
        EXPECT_TRUE(t.find("xyz_body_rotation")->acceptsDegrees()) << type;
        EXPECT_EQ(t.defaultText(*t.find("quadrant")), "all") << type;
        EXPECT_EQ(t.defaultText(*t.find("active")), "true") << type;
        EXPECT_TRUE(t.find("body")->isRequired()) << type;
    }
    EXPECT_EQ(r.get("WrapSphere").attributes->find("radius")->valueBounds().describe("m"),
              "in (0, 100] m");
    EXPECT_EQ(r.get("WrapCylinder").attributes->find("length")->unitName(), "m");
    EXPECT_EQ(r.get("WrapEllipsoid").attributes->find("dimensions")->unitName(), "m");
    EXPECT_EQ(r.get("WrapTorus").attributes->find("inner_radius")->unitName(), "m");
}

TEST(WrapObject, ElementsHoldWhatOpenSimsWrapObjectsHold) {
    const Registry r = test::muscleRegistry();
    const auto model = test::buildModel(withArm(R"(
  <WrapSphere name="s" body="arm" translation="0.01 0.02 0.03" xyz_body_rotation_deg="90 0 0"
              radius="0.02" quadrant="-y" active="false"/>
  <WrapCylinder name="c" body="ground" radius="0.01" length="0.05" quadrant="X"/>
  <WrapEllipsoid name="e" body="arm" dimensions="0.03 0.02 0.01"/>
  <WrapTorus name="t" body="arm" inner_radius="0.01" outer_radius="0.03"/>)"),
                                        r);
    const auto& s = model->findComponentAs<WrapSphereObject>("s")->spec();
    EXPECT_EQ(s.body, "arm");
    EXPECT_EQ(s.translation, (Vec3{0.01, 0.02, 0.03}));
    EXPECT_NEAR(s.xyz_body_rotation[0], SimTK::Pi / 2, 1e-15);
    EXPECT_EQ(s.quadrant, "-y");
    EXPECT_FALSE(s.active);
    const auto sphere =
        std::get<WrapSphere>(model->findComponentAs<WrapObject>("s")->makeSurface());
    EXPECT_EQ(sphere.getRadius(), 0.02);
    EXPECT_EQ(sphere.getQuadrant(), WrapQuadrant::NegativeY);
    const auto cylinder =
        std::get<WrapCylinder>(model->findComponentAs<WrapObject>("c")->makeSurface());
    EXPECT_EQ(cylinder.getLength(), 0.05);
    EXPECT_EQ(cylinder.getQuadrant(), WrapQuadrant::PositiveX);
    EXPECT_EQ(std::get<WrapEllipsoid>(model->findComponentAs<WrapObject>("e")->makeSurface())
                  .getSemiAxes(),
              SimTK::Vec3(0.03, 0.02, 0.01));
    EXPECT_EQ(std::get<WrapTorus>(model->findComponentAs<WrapObject>("t")->makeSurface())
                  .getOuterRadius(),
              0.03);
}

TEST(WrapObject, TheFrameIsBodyFixedXyzAtTheTranslationAndItsOutputsAreInGround) {
    const Registry r = test::muscleRegistry();
    const auto model = test::buildModel(withArm(R"(
  <WrapCylinder name="c" body="arm" translation="0.1 0 0" xyz_body_rotation="0.3 -0.7 1.1"
                radius="0.01" length="0.05"/>)"),
                                        r);
    const WrapObject& c = *model->findComponentAs<WrapObject>("c");
    // OpenSim's setRotationToBodyFixedXYZ: R_BW = Rx(a) Ry(b) Rz(c)
    const SimTK::Rotation expected = SimTK::Rotation(0.3, SimTK::XAxis) *
                                     SimTK::Rotation(-0.7, SimTK::YAxis) *
                                     SimTK::Rotation(1.1, SimTK::ZAxis);
    EXPECT_TRUE(c.calcTransformInBody().R().isSameRotationToWithinAngle(expected, 1e-15));
    SimTK::State s = model->initialState();
    test::setCoordinate(*model, s, "q", SimTK::Pi / 2);
    model->system().realize(s, SimTK::Stage::Position);
    // the arm turned a quarter about z: W's origin (0.1, 0, 0) of the arm is at (0, 0.1, 0)
    const BoundOutput position = bindOutput(*model, "c.position", {}, "", "");
    double p[3];
    position.calc(s, p);
    EXPECT_NEAR(p[0], 0, 1e-15);
    EXPECT_NEAR(p[1], 0.1, 1e-15);
    const BoundOutput orientation = bindOutput(*model, "c.orientation", {}, "", "");
    double quaternion[4];
    orientation.calc(s, quaternion);
    const SimTK::Rotation R_GW(
        SimTK::Quaternion(quaternion[0], quaternion[1], quaternion[2], quaternion[3]));
    EXPECT_TRUE(R_GW.isSameRotationToWithinAngle(
        SimTK::Rotation(SimTK::Pi / 2, SimTK::ZAxis) * expected, 1e-14));
}

TEST(WrapObject, BadDimensionsAndQuadrantsAreReportedAtTheElement) {
    const std::string message = buildError(
        withArm(R"(  <WrapTorus name="t" body="arm" inner_radius="0.03" outer_radius="0.02"/>
  <WrapSphere name="s" body="arm" radius="0.02" quadrant="+w"/>)"));
    for (const char* expected :
         {"wrap.xml:4: error: WrapTorus 't': inner_radius (the tube, 0.03 m) must be smaller "
          "than outer_radius (the ring, 0.02 m)",
          "wrap.xml:5: error: WrapSphere 's': wrap quadrant must be all, x, +x, -x, y, +y, -y, "
          "z, +z or -z (capitals allowed; missing means all) (got '+w')"})
        EXPECT_NE(message.find(expected), std::string::npos) << expected << "\n" << message;
    EXPECT_EQ(
        buildError(withArm(R"(  <WrapCylinder name="c" body="arm" radius="0" length="0.1"/>)")),
        "wrap.xml:4: error: WrapCylinder 'c': radius must be in (0, 100] m (got 0)");
}

TEST(WrapObject, ADimensionOutOfBoundsIsReportedOnceByItsBounds) {
    // a spec made in code (no reader to check its bounds first): the bounds report the radius,
    // and the cylinder's own check stays silent
    const Registry r = test::muscleRegistry();
    ModelSpec spec = readModelString(
        withArm(R"(  <WrapCylinder name="c" body="arm" radius="0.01" length="0.1"/>)"), r, "w.xml");
    static_cast<WrapCylinderSpec*>(spec.upd("c"))->radius = 0;
    EXPECT_EQ(test::inputErrorOf([&] { Model m(spec, r); }),
              "w.xml:4: error: WrapCylinder 'c': radius must be in (0, 100] m (got 0)");
}

TEST(WrapObject, AnUnknownBodyIsReportedWithTheClosestName) {
    const std::string message =
        buildError(withArm(R"(  <WrapSphere name="s" body="amr" radius="0.02"/>
  <WrapSphere name="e" body="elbow" radius="0.02"/>)"));
    EXPECT_NE(message.find("wrap.xml:4: error: WrapSphere 's': body 'amr' names no Body; did you "
                           "mean 'arm'?"),
              std::string::npos)
        << message;
    EXPECT_NE(message.find("wrap.xml:5: error: WrapSphere 'e': body 'elbow' names no Body "
                           "('elbow' is a PinJoint)"),
              std::string::npos)
        << message;
}

TEST(WrapObject, WritesAndReadsBackTheSameSpec) {
    const Registry r = test::muscleRegistry();
    const ModelSpec spec = readModelString(withArm(R"(
  <WrapEllipsoid name="e" body="arm" translation="0 0.01 0" xyz_body_rotation_deg="0 0 30"
                 dimensions="0.008 0.006 0.007" quadrant="-z"/>)"),
                                           r, "w.xml");
    const ModelSpec back = readModelString(writeModelXml(spec, r), r, "back.xml");
    EXPECT_TRUE(sameSpec(r, *spec.find("e"), *back.find("e")));
}

}  // namespace
}  // namespace handexo
