// OpenSim bodies as <Body> elements: mass properties, and the meshes handexo can draw.

#include <filesystem>

#include "ImportContext.h"
#include "handexo/core/Body.h"

namespace handexo::osimport {

namespace fs = std::filesystem;

namespace {

bool isDrawable(const fs::path& file) {
    std::string ext = file.extension().string();
    for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
    return ext == ".obj" || ext == ".stl";
}

// where OpenSim looks for a mesh: the model's folder, then its Geometry folder
fs::path findMesh(const std::string& modelFile, const std::string& mesh) {
    const fs::path folder = fs::path(modelFile).parent_path();
    for (const fs::path& candidate : {fs::path(mesh), folder / mesh, folder / "Geometry" / mesh}) {
        std::error_code ec;
        if (fs::is_regular_file(candidate, ec)) return candidate;
    }
    return {};
}

std::string meshPath(const fs::path& found) {
    return fs::absolute(found).lexically_normal().string();
}

void importMesh(ImportContext& context, const OsimBody& body, const OsimMesh& mesh, BodySpec& out) {
    const std::string file = mesh.mesh_file;
    if (!isDrawable(file)) {
        context.displayOnly(mesh.where, "Mesh", body.name,
                            "mesh '" + file + "' left out: handexo draws .obj and .stl meshes");
        return;
    }
    const fs::path found = findMesh(context.model().sourceFile, file);
    if (found.empty()) {
        context.displayOnly(
            mesh.where, "Mesh", body.name,
            "mesh '" + file + "' left out: not found beside the model or in its Geometry folder");
        return;
    }
    GeometrySpec g;
    g.where = mesh.where;
    g.shape = "mesh";
    g.file = meshPath(found);
    g.scale = mesh.scale_factors;
    out.geometry.push_back(g);
}

void importBody(ImportContext& context, const OsimBody& body) {
    BodySpec& b = context.add<BodySpec>("Body", body.name, body.where);
    b.mass = body.mass;
    b.center_of_mass = body.mass_center;
    b.inertia = body.inertia;
    if (body.mass == 0 && body.inertia != Inertia6{0, 0, 0, 0, 0, 0}) {
        b.inertia = {0, 0, 0, 0, 0, 0};
        context.substituted(body.where, "Body", body.name,
                            "massless body: its inertia is left out (handexo's massless bodies "
                            "have none)");
    }
    for (const OsimMesh& mesh : body.meshes) importMesh(context, body, mesh, b);
}

}  // namespace

void importBodies(ImportContext& context) {
    for (const OsimMesh& mesh : context.model().ground.meshes)
        context.displayOnly(mesh.where, "Mesh", "ground",
                            "mesh '" + mesh.mesh_file +
                                "' on ground left out (handexo draws "
                                "bodies only)");
    for (const OsimBody& body : context.model().bodies) importBody(context, body);
}

}  // namespace handexo::osimport
