#include <gtest/gtest.h>

#include <filesystem>

#include "CoreTestUtil.h"
#include "handexo/core/Body.h"
#include "handexo/core/Geometry.h"

using namespace handexo;

namespace {

std::string bodyWith(const std::string& geometry) {
    return test::modelXml("<Body name=\"b\" mass=\"1\" inertia=\"1 1 1 0 0 0\">\n" + geometry +
                          "\n</Body>\n<WeldJoint name=\"w\" parent=\"ground\" child=\"b\"/>");
}

// the problems of a model with `geometry` on its body
std::string problems(const std::string& geometry) {
    const auto r = test::coreRegistry();
    return test::inputErrorOf([&] { Model m(readModelString(bodyWith(geometry), r, "g.xml"), r); });
}

}  // namespace

TEST(Geometry, BodiesReadAndWriteTheirShapes) {
    const auto r = test::coreRegistry();
    const ModelSpec spec = readModelString(
        bodyWith("<Geometry shape=\"capsule\" from=\"0 0 0\" to=\"0 -0.04 0\" radius=\"0.004\" "
                 "color=\"0.9 0.8 0.7\"/>\n<Geometry shape=\"torus\" radius=\"0.009\" "
                 "tube_radius=\"0.0015\" orientation_deg=\"0 90 0\" opacity=\"0.5\"/>"),
        r, "g.xml");
    const auto& body = *spec.findAs<BodySpec>("b");
    ASSERT_EQ(body.geometry.size(), 2u);
    EXPECT_EQ(body.geometry[0].shape, "capsule");
    EXPECT_TRUE(body.geometry[0].hasEnds());
    EXPECT_EQ(body.geometry[0].where.line, 3);
    EXPECT_NEAR(body.geometry[1].orientation[1], M_PI / 2, 1e-15);
    EXPECT_EQ(body.geometry[1].opacity, 0.5);
    // written and read back: the same spec
    const ModelSpec again = readModelString(writeModelXml(spec, r), r, "again.xml");
    EXPECT_TRUE(sameSpec(r, *spec.find("b"), *again.find("b")));
    Model model(spec, r);  // valid
}

TEST(Geometry, EachShapeNeedsItsSizesAndNoOthers) {
    EXPECT_NE(problems("<Geometry shape=\"sphere\"/>")
                  .find("g.xml:3: error: Body 'b': <Geometry> a sphere needs radius > 0 m"),
              std::string::npos);
    EXPECT_NE(problems("<Geometry shape=\"box\" size=\"0.01 0 0.01\"/>")
                  .find("a box needs size > 0 m in x, y and z"),
              std::string::npos);
    EXPECT_NE(problems("<Geometry shape=\"sphere\" radius=\"0.01\" size=\"1 1 1\"/>")
                  .find("a sphere takes no size"),
              std::string::npos);
    EXPECT_NE(problems("<Geometry shape=\"cylinder\" radius=\"0.01\"/>")
                  .find("needs length > 0 m, or two different points from and to"),
              std::string::npos);
    EXPECT_NE(problems("<Geometry shape=\"capsule\" radius=\"0.01\" from=\"0 0 0\" to=\"1 0 0\" "
                       "length=\"1\"/>")
                  .find("takes either from and to, or location, orientation and length"),
              std::string::npos);
    EXPECT_NE(problems("<Geometry shape=\"torus\" radius=\"0.01\" tube_radius=\"0.02\"/>")
                  .find("a torus needs 0 < tube_radius < radius"),
              std::string::npos);
    EXPECT_NE(problems("<Geometry shape=\"ellipsoid\" radii=\"1 1 1\" color=\"1 2 0\"/>")
                  .find("color must be three numbers in [0, 1] (sRGB)"),
              std::string::npos);
    EXPECT_NE(problems("<Geometry shape=\"cone\"/>").find("shape"), std::string::npos);
    EXPECT_NE(problems("<Geometry shape=\"box\" size=\"1 1 1\" opacity=\"0\"/>").find("opacity"),
              std::string::npos);
}

TEST(Geometry, MeshFilesAreFoundBesideTheModelFile) {
    const std::string mesh = test::writeTempFile("handexo_geometry", "meshes/bone.obj",
                                                 "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    const std::string model = test::writeTempFile(
        "handexo_geometry", "model.xml",
        bodyWith(
            "<Geometry shape=\"mesh\" file=\"meshes/bone.obj\" scale=\"0.001 0.001 0.001\"/>"));
    const auto r = test::coreRegistry();
    ModelSpec spec = readModelFile(model, r);
    Model built(spec, r);  // found
    EXPECT_EQ(geometryFilePath(spec.findAs<BodySpec>("b")->geometry[0]), mesh);
    // absolute for a copy written elsewhere
    makeGeometryPathsAbsolute(spec);
    EXPECT_EQ(spec.findAs<BodySpec>("b")->geometry[0].file, mesh);
    EXPECT_NE(
        problems("<Geometry shape=\"mesh\" file=\"missing.stl\"/>").find("cannot read mesh file"),
        std::string::npos);
    EXPECT_NE(problems("<Geometry shape=\"mesh\" file=\"bone.ply\"/>")
                  .find("file 'bone.ply' is neither .obj nor .stl"),
              std::string::npos);
    EXPECT_NE(problems("<Geometry shape=\"mesh\" file=\"/dev/zero.stl\"/>").find("cannot read"),
              std::string::npos);
}
