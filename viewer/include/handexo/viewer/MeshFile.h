#pragma once
/// \file
/// Triangle meshes from Wavefront .obj and STL (ASCII or binary) files, for `<Geometry
/// shape="mesh">`. Only positions and faces are read (polygons become triangle fans; normals,
/// texture coordinates, materials and groups are ignored): the viewer shades by face.

#include <array>
#include <string>
#include <vector>

namespace handexo {

struct TriangleMesh {
    std::vector<std::array<double, 3>> vertices;  ///< in the file's units and frame
    std::vector<std::array<int, 3>> triangles;    ///< vertex indices, counter-clockwise
};

/// Largest mesh file readMeshFile reads, bytes (a page embeds every vertex).
constexpr unsigned long long kMaxMeshFileBytes = 64ull << 20;

/// Reads `path` (.obj or .stl by extension, any case). Throws InputError with FILE:LINE for an
/// unreadable file, a malformed line, a face index out of range or a mesh with no triangles.
TriangleMesh readMeshFile(const std::string& path);
/// The same from text (or bytes); `fileName` chooses the format and names the file in messages.
TriangleMesh parseObj(const std::string& text, const std::string& fileName);
TriangleMesh parseStl(const std::string& bytes, const std::string& fileName);

}  // namespace handexo
