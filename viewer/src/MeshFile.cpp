#include "handexo/viewer/MeshFile.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "handexo/base/Diagnostics.h"

namespace handexo {

namespace {

[[noreturn]] void fail(const std::string& file, int line, const std::string& message) {
    throw InputError(SourceLocation{file, line}, "", "", message);
}

bool finite(const std::array<double, 3>& v) {
    return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
}

void requireTriangles(const TriangleMesh& mesh, const std::string& file) {
    if (mesh.triangles.empty()) fail(file, 0, "the mesh has no triangles");
}

// an OBJ face corner "v", "v/vt", "v//vn" or "v/vt/vn": the vertex index, 0-based
int objIndex(const std::string& corner, int vertexCount, const std::string& file, int line) {
    const std::string v = corner.substr(0, corner.find('/'));
    char* end = nullptr;
    const long i = std::strtol(v.c_str(), &end, 10);
    if (v.empty() || *end != '\0' || i == 0)
        fail(file, line, "face corner '" + corner + "' is not a vertex index");
    // negative indices count back from the last vertex read so far
    const long k = i > 0 ? i - 1 : vertexCount + i;
    if (k < 0 || k >= vertexCount)
        fail(file, line,
             "face index " + std::to_string(i) + " names no vertex (" +
                 std::to_string(vertexCount) + " read so far)");
    return int(k);
}

TriangleMesh parseAsciiStl(const std::string& text, const std::string& file) {
    TriangleMesh mesh;
    std::istringstream in(text);
    std::string line;
    int lineNumber = 0, corners = 0;
    while (std::getline(in, line)) {
        ++lineNumber;
        std::istringstream words(line);
        std::string word;
        if (!(words >> word) || word != "vertex") continue;
        std::array<double, 3> p{};
        if (!(words >> p[0] >> p[1] >> p[2]) || !finite(p))
            fail(file, lineNumber, "expected 'vertex x y z'");
        mesh.vertices.push_back(p);
        if (++corners % 3 == 0) {
            const int n = int(mesh.vertices.size());
            mesh.triangles.push_back({n - 3, n - 2, n - 1});
        }
    }
    if (corners % 3 != 0) fail(file, lineNumber, "a facet with fewer than three vertices");
    return mesh;
}

}  // namespace

TriangleMesh parseObj(const std::string& text, const std::string& file) {
    TriangleMesh mesh;
    std::istringstream in(text);
    std::string line;
    int lineNumber = 0;
    while (std::getline(in, line)) {
        ++lineNumber;
        std::istringstream words(line);
        std::string key;
        if (!(words >> key) || key[0] == '#') continue;
        if (key == "v") {
            std::array<double, 3> p{};
            if (!(words >> p[0] >> p[1] >> p[2]) || !finite(p))
                fail(file, lineNumber, "expected 'v x y z'");
            mesh.vertices.push_back(p);
        } else if (key == "f") {
            std::vector<int> corners;
            for (std::string c; words >> c;)
                corners.push_back(objIndex(c, int(mesh.vertices.size()), file, lineNumber));
            if (corners.size() < 3) fail(file, lineNumber, "a face needs three or more vertices");
            for (std::size_t k = 1; k + 1 < corners.size(); ++k)
                mesh.triangles.push_back({corners[0], corners[k], corners[k + 1]});
        }
    }
    requireTriangles(mesh, file);
    return mesh;
}

TriangleMesh parseStl(const std::string& bytes, const std::string& file) {
    // binary: an 80-byte header, a count, then 50 bytes a triangle; an ASCII file never has
    // exactly that size (and a binary header may well begin with "solid")
    if (bytes.size() >= 84) {
        std::uint32_t count = 0;
        std::memcpy(&count, bytes.data() + 80, 4);
        if (bytes.size() == 84 + 50 * std::uint64_t(count)) {
            TriangleMesh mesh;
            mesh.vertices.reserve(3 * count);
            for (std::uint32_t t = 0; t < count; ++t) {
                const char* facet = bytes.data() + 84 + 50 * std::size_t(t);
                for (int c = 0; c < 3; ++c) {
                    float xyz[3];
                    std::memcpy(xyz, facet + 12 + 12 * c, 12);
                    const std::array<double, 3> p{xyz[0], xyz[1], xyz[2]};
                    if (!finite(p))
                        fail(file, 0, "triangle " + std::to_string(t) + " has a non-finite vertex");
                    mesh.vertices.push_back(p);
                }
                const int n = int(mesh.vertices.size());
                mesh.triangles.push_back({n - 3, n - 2, n - 1});
            }
            requireTriangles(mesh, file);
            return mesh;
        }
    }
    if (bytes.compare(0, 5, "solid") != 0)
        fail(file, 0,
             "neither a binary STL (84 + 50 bytes a triangle) nor an ASCII one ('solid ...')");
    TriangleMesh mesh = parseAsciiStl(bytes, file);
    requireTriangles(mesh, file);
    return mesh;
}

TriangleMesh readMeshFile(const std::string& path) {
    namespace fs = std::filesystem;
    // (a device or a fifo would be read for ever)
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) fail(path, 0, "the mesh file is not a readable file");
    if (fs::file_size(path, ec) > kMaxMeshFileBytes)
        fail(path, 0,
             "the mesh file is larger than " + std::to_string(kMaxMeshFileBytes >> 20) +
                 " MB; decimate it first");
    std::ifstream in(path, std::ios::binary);
    if (!in) fail(path, 0, "cannot open the mesh file");
    std::ostringstream content;
    content << in.rdbuf();
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return std::tolower(c); });
    if (ext == ".obj") return parseObj(content.str(), path);
    if (ext == ".stl") return parseStl(content.str(), path);
    fail(path, 0, "a mesh file must be .obj or .stl");
}

}  // namespace handexo
