#include <gtest/gtest.h>

#include <cstring>

#include "TestSupport.h"
#include "handexo/viewer/MeshFile.h"

using namespace handexo;

TEST(MeshFile, ObjPolygonsBecomeTriangleFans) {
    const TriangleMesh m = parseObj(
        "# a unit square and a triangle\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvn 0 0 1\n"
        "f 1//1 2//1 3//1 4//1\nf -4/1 -3/2/1 -1\n",
        "square.obj");
    ASSERT_EQ(m.vertices.size(), 4u);
    ASSERT_EQ(m.triangles.size(), 3u);
    EXPECT_EQ(m.triangles[0], (std::array<int, 3>{0, 1, 2}));
    EXPECT_EQ(m.triangles[1], (std::array<int, 3>{0, 2, 3}));
    EXPECT_EQ(m.triangles[2], (std::array<int, 3>{0, 1, 3}));  // negative: from the last vertex
}

TEST(MeshFile, ObjErrorsNameTheLine) {
    EXPECT_NE(test::inputErrorOf([] {
                  parseObj("v 0 0 0\nv 1 0 0\nf 1 2 7\n", "a.obj");
              }).find("a.obj:3: error: face index 7 names no vertex (2 read so far)"),
              std::string::npos);
    EXPECT_NE(test::inputErrorOf([] {
                  parseObj("v 0 zero 0\n", "b.obj");
              }).find("b.obj:1: error: expected 'v x y z'"),
              std::string::npos);
    EXPECT_NE(test::inputErrorOf([] { parseObj("v 0 0 0\n", "c.obj"); }).find("no triangles"),
              std::string::npos);
}

TEST(MeshFile, StlAsciiAndBinaryGiveTheSameTriangles) {
    const std::string ascii =
        "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\n"
        "endloop\nendfacet\nendsolid t\n";
    std::string binary(80, ' ');
    binary.replace(0, 5, "solid");  // a binary header may begin as an ASCII file does
    const std::uint32_t count = 1;
    binary.append(reinterpret_cast<const char*>(&count), 4);
    const float facet[12] = {0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0};
    binary.append(reinterpret_cast<const char*>(facet), sizeof facet);
    binary.append(2, '\0');
    for (const TriangleMesh& m : {parseStl(ascii, "a.stl"), parseStl(binary, "b.stl")}) {
        ASSERT_EQ(m.triangles.size(), 1u);
        EXPECT_EQ(m.vertices[1], (std::array<double, 3>{1, 0, 0}));
        EXPECT_EQ(m.vertices[2], (std::array<double, 3>{0, 1, 0}));
    }
    EXPECT_NE(test::inputErrorOf([] { parseStl("garbage", "c.stl"); }).find("neither a binary"),
              std::string::npos);
}

TEST(MeshFile, ReadsOnlyRegularFilesOfAReasonableSize) {
    EXPECT_NE(test::inputErrorOf([] { readMeshFile("/dev/zero.stl"); }).find("not a readable file"),
              std::string::npos);
    const std::string path =
        test::writeTempFile("handexo_mesh", "t.OBJ", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    EXPECT_EQ(readMeshFile(path).triangles.size(), 1u);  // the extension in any case
}
