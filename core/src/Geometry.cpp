#include "handexo/core/Geometry.h"

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "handexo/base/ModelSpec.h"
#include "handexo/core/Body.h"

namespace handexo {

namespace {

bool positive(const Vec3& v) {
    return v[0] > 0 && v[1] > 0 && v[2] > 0;
}

bool isZero(const Vec3& v) {
    return v[0] == 0 && v[1] == 0 && v[2] == 0;
}

std::string lowercaseExtension(const std::string& file) {
    std::string ext = std::filesystem::path(file).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return std::tolower(c); });
    return ext;
}

}  // namespace

const std::vector<std::string>& geometryShapes() {
    static const std::vector<std::string> shapes = {"sphere",    "capsule", "cylinder", "box",
                                                    "ellipsoid", "torus",   "mesh"};
    return shapes;
}

std::shared_ptr<const AttributeTable> geometryAttributes() {
    using G = GeometrySpec;
    auto t = AttributeTable::forRecord<G>();
    t->text<G>("shape", &G::shape)
        .required()
        .choices(geometryShapes())
        .doc("what to draw; the sizes it takes are listed with each size");
    t->vec3<G>("location", &G::location)
        .unit("m")
        .doc("the shape frame's origin in the body frame");
    t->angles3<G>("orientation", &G::orientation)
        .doc(
            "the shape frame in the body frame (body-fixed x-y-z); capsules, cylinders and tori "
            "have their axis along its z");
    t->vec3<G>("from", &G::from)
        .unit("m")
        .doc(
            "capsule, cylinder: one end of the axis in the body frame (with `to`, instead of "
            "location, orientation and length)");
    t->vec3<G>("to", &G::to).unit("m").doc("capsule, cylinder: the other end of the axis");
    t->real<G>("radius", &G::radius)
        .unit("m")
        .bounds(Bounds::nonNegative())
        .doc("sphere, capsule, cylinder; torus: radius of its centre line");
    t->real<G>("length", &G::length)
        .unit("m")
        .bounds(Bounds::nonNegative())
        .doc("capsule: between the centres of its end caps; cylinder: its length");
    t->real<G>("tube_radius", &G::tube_radius)
        .unit("m")
        .bounds(Bounds::nonNegative())
        .doc("torus: radius of its tube (< radius)");
    t->vec3<G>("size", &G::size).unit("m").doc("box: edge lengths along x y z");
    t->vec3<G>("radii", &G::radii).unit("m").doc("ellipsoid: semi-axes along x y z");
    t->text<G>("file", &G::file)
        .doc("mesh: a Wavefront .obj or STL file (ASCII or binary), relative to this model file");
    t->vec3<G>("scale", &G::scale).doc("mesh: metres per file unit along x y z (0.001 for mm)");
    t->vec3<G>("color", &G::color).doc("sRGB colour, each component in [0, 1]");
    t->real<G>("opacity", &G::opacity)
        .bounds({0, 1, false, true})
        .doc("1 is opaque, smaller is see-through");
    return t;
}

std::vector<std::string> geometryProblems(const GeometrySpec& g) {
    std::vector<std::string> problems;
    const std::string& s = g.shape;
    const std::string a = s == "ellipsoid" ? "an " + s : "a " + s;
    auto uses = [&](std::initializer_list<const char*> shapes) {
        return std::find(shapes.begin(), shapes.end(), s) != shapes.end();
    };
    auto notTaken = [&](const std::string& attribute, bool given) {
        if (given) problems.push_back(a + " takes no " + attribute);
    };
    // sizes the shape needs
    if (uses({"sphere", "capsule", "cylinder", "torus"}) && !(g.radius > 0))
        problems.push_back(a + " needs radius > 0 m");
    if (uses({"capsule", "cylinder"})) {
        if (g.hasEnds() && (g.length != 0 || !isZero(g.location) || !isZero(g.orientation)))
            problems.push_back(a +
                               " takes either from and to, or location, orientation and length");
        else if (!g.hasEnds() && !(g.length > 0))
            problems.push_back(a + " needs length > 0 m, or two different points from and to");
    }
    if (s == "torus" && !(g.tube_radius > 0 && g.tube_radius < g.radius))
        problems.push_back("a torus needs 0 < tube_radius < radius");
    if (s == "box" && !positive(g.size)) problems.push_back("a box needs size > 0 m in x, y and z");
    if (s == "ellipsoid" && !positive(g.radii))
        problems.push_back("an ellipsoid needs radii > 0 m in x, y and z");
    if (s == "mesh") {
        const std::string ext = lowercaseExtension(g.file);
        if (g.file.empty())
            problems.push_back("a mesh needs file (an .obj or .stl file)");
        else if (ext != ".obj" && ext != ".stl")
            problems.push_back("file '" + g.file + "' is neither .obj nor .stl");
        else if (std::error_code ec; !std::filesystem::is_regular_file(geometryFilePath(g), ec) ||
                                     !std::ifstream(geometryFilePath(g)))
            problems.push_back("cannot read mesh file '" + geometryFilePath(g) + "'");
        if (!positive(g.scale)) problems.push_back("a mesh needs scale > 0 in x, y and z");
    }
    // sizes it does not take (a typo or a changed shape)
    const GeometrySpec defaults;
    notTaken("radius", !uses({"sphere", "capsule", "cylinder", "torus"}) && g.radius != 0);
    notTaken("length", !uses({"capsule", "cylinder"}) && g.length != 0);
    notTaken("from/to", !uses({"capsule", "cylinder"}) && g.hasEnds());
    notTaken("tube_radius", s != "torus" && g.tube_radius != 0);
    notTaken("size", s != "box" && !isZero(g.size));
    notTaken("radii", s != "ellipsoid" && !isZero(g.radii));
    notTaken("file", s != "mesh" && !g.file.empty());
    notTaken("scale", s != "mesh" && g.scale != defaults.scale);
    for (double c : g.color)
        if (!(c >= 0 && c <= 1)) {
            problems.push_back("color must be three numbers in [0, 1] (sRGB)");
            break;
        }
    return problems;
}

std::string geometryFilePath(const GeometrySpec& g) {
    namespace fs = std::filesystem;
    const fs::path file(g.file);
    if (file.is_absolute() || g.where.file.empty()) return file.lexically_normal().string();
    return (fs::absolute(fs::path(g.where.file)).parent_path() / file).lexically_normal().string();
}

void makeGeometryPathsAbsolute(ModelSpec& spec) {
    for (std::size_t i = 0; i < spec.size(); ++i)
        if (auto* body = dynamic_cast<BodySpec*>(&spec.upd(i)))
            for (GeometrySpec& g : body->geometry)
                if (!g.file.empty()) {
                    g.file = geometryFilePath(g);
                }
}

}  // namespace handexo
