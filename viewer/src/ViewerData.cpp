#include "handexo/viewer/ViewerData.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "handexo/base/Diagnostics.h"
#include "handexo/core/Model.h"
#include "handexo/viewer/MeshFile.h"

namespace handexo {

namespace {

// rounded to `step` (positions to 1e-10 m): a third of the page's size, no visible loss
std::vector<double> rounded(const std::vector<double>& values, double step) {
    std::vector<double> out(values.size());
    for (std::size_t i = 0; i < values.size(); ++i)
        out[i] = std::round(values[i] / step) * step + 0.0;  // (no -0)
    return out;
}

// the largest of 1, 2, 5 x 10^k at most x (x > 0)
double niceFloor(double x) {
    const double decade = std::pow(10.0, std::floor(std::log10(x)));
    for (double m : {5.0, 2.0, 1.0})
        if (m * decade <= x) return m * decade;
    return decade;
}

// the smallest of 1, 2, 5 x 10^k at least x (x > 0)
double niceCeil(double x) {
    const double decade = std::pow(10.0, std::floor(std::log10(x)));
    for (double m : {1.0, 2.0, 5.0, 10.0})
        if (m * decade >= x * (1 - 1e-12)) return m * decade;
    return 10 * decade;
}

double largest(const std::vector<std::vector<double>>& series) {
    double m = 0;
    for (const auto& s : series)
        for (double v : s)
            if (std::isfinite(v)) m = std::max(m, v);
    return m;
}

nlohmann::json meshJson(const SceneShape& s) {
    const TriangleMesh mesh = readMeshFile(s.meshFile);
    std::vector<double> positions;
    positions.reserve(3 * mesh.vertices.size());
    for (const auto& v : mesh.vertices)
        for (int i = 0; i < 3; ++i) positions.push_back(v[i] * s.scale[i]);
    std::vector<int> indices;
    indices.reserve(3 * mesh.triangles.size());
    for (const auto& t : mesh.triangles) indices.insert(indices.end(), t.begin(), t.end());
    return {{"positions", rounded(positions, 1e-10)}, {"indices", indices}};
}

nlohmann::json shapeJson(const SceneShape& s, int body) {
    nlohmann::json j = {
        {"body", body},           {"shape", s.shape},           {"origin", s.origin},
        {"position", s.position}, {"quaternion", s.quaternion}, {"color", s.color},
        {"opacity", s.opacity}};
    if (s.radius > 0) j["radius"] = s.radius;
    if (s.length > 0) j["length"] = s.length;
    if (s.tubeRadius > 0) j["tubeRadius"] = s.tubeRadius;
    if (s.shape == "box") j["size"] = s.size;
    if (s.shape == "ellipsoid") j["radii"] = s.radii;
    if (s.shape == "mesh") j["mesh"] = meshJson(s);
    return j;
}

nlohmann::json runJson(const ViewerRun& r) {
    return {{"label", r.label},
            {"source", r.source},
            {"frames", r.time.size()},
            {"time", r.time},
            {"bodyPoses", rounded(r.bodyPoses, 1e-10)},
            {"musclePoints", rounded(r.musclePoints, 1e-10)},
            {"ringCentres", rounded(r.ringCentres, 1e-10)},
            {"ringForces", rounded(r.ringForces, 1e-10)},
            {"activation", r.activation},
            {"force", r.force},
            {"normalizedForce", r.normalizedForce},
            {"drivenCoordinate", r.drivenCoordinate},
            {"drivenAngleDeg", r.drivenAngleDeg},
            {"motorAngleDeg", r.motorAngleDeg},
            {"ringForceZ", r.ringForceZ}};
}

std::string sameModelProblem(const ViewerModelInfo& a, const ViewerModelInfo& b) {
    if (a.bodies != b.bodies) return "other bodies";
    if (a.muscles.size() != b.muscles.size()) return "other muscles";
    for (std::size_t i = 0; i < a.muscles.size(); ++i)
        if (a.muscles[i].name != b.muscles[i].name || a.muscles[i].points != b.muscles[i].points)
            return "other muscles";
    if (a.rings.size() != b.rings.size()) return "other rings";
    return "";
}

// a run folder's name ("results/passive/" -> "passive"), a model file's stem
std::string defaultLabel(const std::string& path) {
    std::filesystem::path p = std::filesystem::path(path).lexically_normal();
    if (p.filename().empty()) p = p.parent_path();
    return std::filesystem::is_directory(p) ? p.filename().string() : p.stem().string();
}

}  // namespace

nlohmann::json makeViewerData(const ViewerModelInfo& info, const std::vector<SceneShape>& shapes,
                              const std::vector<ViewerRun>& runs) {
    nlohmann::json model;
    model["bodies"] = info.bodies;
    model["shapes"] = nlohmann::json::array();
    for (const SceneShape& s : shapes) {
        const auto it = std::find(info.bodies.begin(), info.bodies.end(), s.body);
        if (it == info.bodies.end()) continue;  // on ground: nothing moves it, nothing drawn
        model["shapes"].push_back(shapeJson(s, int(it - info.bodies.begin())));
    }
    model["muscles"] = nlohmann::json::array();
    for (const auto& m : info.muscles)
        model["muscles"].push_back({{"name", m.name},
                                    {"points", m.points},
                                    {"group", m.group},
                                    {"maxIsometricForce", m.maxIsometricForce}});
    model["rings"] = nlohmann::json::array();
    for (const auto& r : info.rings)
        model["rings"].push_back(
            {{"name", r.name}, {"ringBody", r.ringBody}, {"fingerBody", r.fingerBody}});

    // one colour bar and one arrow scale for every run of the page
    double peakForce = 0, peakNormalized = 0, peakRing = 0;
    for (const ViewerRun& r : runs) {
        peakForce = std::max(peakForce, largest(r.force));
        peakNormalized = std::max(peakNormalized, largest(r.normalizedForce));
        for (std::size_t i = 0; i + 2 < r.ringForces.size(); i += 3)
            peakRing = std::max(
                peakRing, std::hypot(r.ringForces[i], r.ringForces[i + 1], r.ringForces[i + 2]));
    }
    nlohmann::json quantities = {
        {"activation", {{"label", "activation"}, {"unit", ""}, {"min", 0}, {"max", 1}}},
        {"force",
         {{"label", "muscle force"},
          {"unit", "N"},
          {"min", 0},
          {"max", peakForce > 0 ? niceCeil(peakForce) : 1.0}}},
        {"normalized_force",
         {{"label", "force / max isometric force"},
          {"unit", ""},
          {"min", 0},
          {"max", std::max(1.0, peakNormalized)}}}};
    nlohmann::json data = {{"format", "handexo-view"},
                           {"version", kViewerDataVersion},
                           {"generator", std::string("handexo ") + HANDEXO_VERSION},
                           {"model", model},
                           {"quantities", quantities},
                           // the largest ring force drawn 30 mm long, at a round scale
                           {"forceScale", peakRing > 0 ? niceFloor(0.03 / peakRing) : 0.01},
                           {"runs", nlohmann::json::array()}};
    for (const ViewerRun& r : runs) data["runs"].push_back(runJson(r));
    return data;
}

nlohmann::json makeViewerData(const std::vector<std::string>& paths,
                              const std::vector<std::string>& labels, const Registry& registry) {
    if (paths.empty()) throw InputError("no run folder or model file to view");
    std::vector<ViewerRun> runs;
    ViewerModelInfo first;
    std::vector<SceneShape> shapes;
    for (std::size_t k = 0; k < paths.size(); ++k) {
        const RunSource source(paths[k], registry);
        const ViewerModelInfo info = calcViewerModelInfo(source.model(), source.timeseries());
        if (k == 0) {
            first = info;
            shapes = calcSceneShapes(source.model());
        } else if (const std::string p = sameModelProblem(first, info); !p.empty()) {
            throw InputError(paths[k] + ": its model has " + p + " than " + paths[0] +
                             "'s; one page draws runs of one model");
        }
        const std::string label =
            k < labels.size() && !labels[k].empty() ? labels[k] : defaultLabel(paths[k]);
        runs.push_back(replayRun(source, first, label));
    }
    return makeViewerData(first, shapes, runs);
}

}  // namespace handexo
