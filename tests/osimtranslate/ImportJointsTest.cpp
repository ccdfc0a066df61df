// OpenSim's joint types moved as OpenSim defines them: a station of the child at given
// coordinates against the closed form of each joint's motion.

#include "ImportTestSupport.h"
#include "handexo/core/PinJoint.h"

namespace handexo::test {
namespace {

using SimTK::Rotation;
using SimTK::Vec3;

const Vec3 kStation(0.1, 0.2, 0.3);  // in the child's frame

// the station in ground after setting `values` of the joint's coordinates
Vec3 moved(const std::string& type, const std::vector<std::string>& names,
           const std::vector<double>& values, const std::string& inner = "") {
    std::string coordinates;
    for (const std::string& n : names) coordinates += osimCoordinate(n);
    const ImportedModel imported = importText(
        osim40600(osimBody("b"), osimJoint(type, "j", "b", coordinates, "0 1 0", inner)));
    auto model = buildImported(imported);
    SimTK::State s = model->initialState();
    for (std::size_t i = 0; i < names.size(); ++i) setQ(*model, s, names[i], values[i]);
    model->system().realize(s, SimTK::Stage::Position);
    return stationInGround(*model, s, "b", kStation);
}

void expectNear(const Vec3& a, const Vec3& b) {
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(a[k], b[k], 1e-12) << k;
}

const Vec3 kF(0, 1, 0);  // the joint frame F's origin in ground

TEST(ImportJoints, PinJointTurnsAboutTheJointFramesZ) {
    expectNear(moved("PinJoint", {"q"}, {0.7}), kF + Rotation(0.7, SimTK::ZAxis) * kStation);
}

TEST(ImportJoints, SliderJointMovesAlongTheJointFramesX) {
    expectNear(moved("SliderJoint", {"q"}, {0.25}), kF + Vec3(0.25, 0, 0) + kStation);
}

TEST(ImportJoints, UniversalJointTurnsAboutXThenTheNewY) {
    const Rotation R = Rotation(0.4, SimTK::XAxis) * Rotation(-0.3, SimTK::YAxis);
    expectNear(moved("UniversalJoint", {"a", "b"}, {0.4, -0.3}), kF + R * kStation);
}

TEST(ImportJoints, GimbalJointTurnsBodyFixedXYZ) {
    const Rotation R =
        Rotation(0.4, SimTK::XAxis) * Rotation(-0.3, SimTK::YAxis) * Rotation(0.2, SimTK::ZAxis);
    expectNear(moved("GimbalJoint", {"x", "y", "z"}, {0.4, -0.3, 0.2}), kF + R * kStation);
}

TEST(ImportJoints, PlanarJointTurnsAboutZAndMovesInXY) {
    expectNear(moved("PlanarJoint", {"rz", "tx", "ty"}, {0.5, 0.1, -0.2}),
               kF + Vec3(0.1, -0.2, 0) + Rotation(0.5, SimTK::ZAxis) * kStation);
}

TEST(ImportJoints, FreeJointTranslatesInTheJointFrame) {
    const std::vector<std::string> names{"rx", "ry", "rz", "tx", "ty", "tz"};
    expectNear(moved("FreeJoint", names, {0, 0, 0, 0.1, 0.2, 0.3}),
               kF + Vec3(0.1, 0.2, 0.3) + kStation);
}

TEST(ImportJoints, BallJointIsABallJointWithItsThreeCoordinates) {
    const ImportedModel m = importText(osim40600(
        osimBody("b"), osimJoint("BallJoint", "j", "b",
                                 osimCoordinate("x") + osimCoordinate("y") + osimCoordinate("z"))));
    auto model = buildImported(m);
    EXPECT_EQ(model->spec().find("j")->typeName(), "BallJoint");
    for (const char* q : {"x", "y", "z"}) EXPECT_NO_THROW(model->built().coordinateHandle(q));
}

TEST(ImportJoints, WeldJointHoldsTheChildAtItsFrame) {
    const ImportedModel m =
        importText(osim40600(osimBody("b"), osimJoint("WeldJoint", "j", "b", "", "0 1 0")));
    auto model = buildImported(m);
    SimTK::State s = model->initialState();
    model->system().realize(s, SimTK::Stage::Position);
    expectNear(stationInGround(*model, s, "b", kStation), kF + kStation);
}

// a knee-like CustomJoint: rotation1 about z by q, translation1 along x by a spline of q
const char* kCustomTransform = R"(<SpatialTransform>
  <TransformAxis name="rotation1"><coordinates>q</coordinates><axis>0 0 1</axis></TransformAxis>
  <TransformAxis name="rotation2"><coordinates></coordinates><axis>0 1 0</axis></TransformAxis>
  <TransformAxis name="rotation3"><coordinates></coordinates><axis>1 0 0</axis></TransformAxis>
  <TransformAxis name="translation1"><coordinates>q</coordinates><axis>1 0 0</axis>
    <LinearFunction name="function"><coefficients>0.5 0.01</coefficients></LinearFunction>
  </TransformAxis>
  <TransformAxis name="translation2"><coordinates></coordinates><axis>0 1 0</axis></TransformAxis>
  <TransformAxis name="translation3"><coordinates></coordinates><axis>0 0 1</axis>
    <Constant name="function"><value>0.02</value></Constant>
  </TransformAxis>
</SpatialTransform>)";

TEST(ImportJoints, CustomJointAppliesItsSpatialTransform) {
    // an axis with a coordinate and no function is OpenSim's identity
    const double q = 0.6;
    expectNear(moved("CustomJoint", {"q"}, {q}, kCustomTransform),
               kF + Vec3(0.5 * q + 0.01, 0, 0.02) + Rotation(q, SimTK::ZAxis) * kStation);
}

TEST(ImportJoints, CoordinatePropertiesCarryOver) {
    const std::string c =
        "<Coordinate name=\"q\"><default_value>0.2</default_value><default_speed_value>0.5"
        "</default_speed_value><range>-1 1.5</range><clamped>true</clamped></Coordinate>";
    const ImportedModel m =
        importText(osim40600(osimBody("b"), osimJoint("PinJoint", "j", "b", c)));
    const auto* pin = m.spec.findAs<PinJointSpec>("j");
    ASSERT_TRUE(pin);
    EXPECT_EQ(pin->coordinate, "q");
    EXPECT_EQ(pin->default_value, 0.2);
    EXPECT_EQ(pin->default_speed, 0.5);
    EXPECT_EQ(pin->range_min, -1);
    EXPECT_EQ(pin->range_max, 1.5);
    EXPECT_TRUE(pin->clamped);
    EXPECT_FALSE(pin->locked);
}

TEST(ImportJoints, ADefaultOutsideTheRangeWidensTheRangeWithANote) {
    const std::string c =
        "<Coordinate name=\"q\"><default_value>2</default_value><range>-1 1"
        "</range></Coordinate>";
    const ImportedModel m =
        importText(osim40600(osimBody("b"), osimJoint("PinJoint", "j", "b", c)));
    EXPECT_EQ(m.spec.findAs<PinJointSpec>("j")->range_max, 2);
    ASSERT_EQ(countNotes(m, TranslationNoteKind::Substituted), 1u);
    EXPECT_NE(notesOf(m.notes, TranslationNoteKind::Substituted)[0].str().find("m.osim:"),
              std::string::npos);
    EXPECT_NO_THROW(buildImported(m));
}

TEST(ImportJoints, AnAxisOfTwoCoordinatesIsAnErrorAtItsLine) {
    std::string transform = kCustomTransform;
    transform.replace(transform.find("<coordinates>q</coordinates><axis>1 0 0"),
                      std::string("<coordinates>q</coordinates>").size(),
                      "<coordinates>q p</coordinates>");
    const std::string text = osim40600(
        osimBody("b"), osimJoint("CustomJoint", "j", "b", osimCoordinate("q") + osimCoordinate("p"),
                                 "0 1 0", transform));
    const std::string error = inputErrorOf([&] { importText(text); });
    EXPECT_NE(error.find("m.osim:"), std::string::npos) << error;
    EXPECT_NE(error.find("follows 2 coordinates"), std::string::npos) << error;
}

}  // namespace
}  // namespace handexo::test
