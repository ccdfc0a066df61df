#include "handexo/core/ModelSummary.h"

#include <nlohmann/json.hpp>
#include <sstream>

#include "handexo/core/Model.h"
#include "handexo/core/ModelOutputs.h"
#include "handexo/core/SystemBuilder.h"

namespace handexo {

namespace {

// independent DOFs = mobilities - rank of the constraint Jacobian G at the state
int independentDofs(const Model& model, const SimTK::State& state) {
    const SimTK::SimbodyMatterSubsystem& matter = model.matter();
    const int nu = state.getNU();
    SimTK::Matrix G;
    matter.calcG(state, G);
    if (G.nrow() == 0) return nu;
    SimTK::FactorQTZ qtz(G, 1e-10);
    return nu - qtz.getRank();
}

}  // namespace

nlohmann::json summarizeModel(const Model& model) {
    using nlohmann::json;
    const SimTK::State& state = model.initialState();
    const SystemBuilder& built = model.built();
    json out;
    out["source"] = model.spec().sourceFile;
    out["mobilities"] = state.getNU();
    // every constraint appears at the acceleration level
    out["constraint_equations"] = state.getNUDotErr();
    out["independent_dofs"] = independentDofs(model, state);
    out["constraint_error"] =
        state.getQErr().size() ? SimTK::max(SimTK::abs(state.getQErr())) : 0.0;
    json bodies = json::array(), joints = json::array(), coordinates = json::array(),
         constraints = json::array(), muscles = json::array(), forces = json::array(),
         markers = json::array(), settings = json::array();
    for (const auto& c : model.components()) {
        json entry{{"name", c->name()}, {"type", c->typeName()}};
        c->describe(model, state, entry);
        // what a Report, an analysis or a control law can read of it
        json outputs = json::array();
        for (const BoundOutput& b : bindOutputs(model, *c))
            outputs.push_back({{"name", b.name},
                               {"path", b.path()},
                               {"type", toString(b.info->type)},
                               {"unit", b.info->unit},
                               {"stage", toString(b.info->stage)}});
        entry["outputs"] = outputs;
        switch (c->kind()) {
            case ComponentKind::Body:
                bodies.push_back(entry);
                break;
            case ComponentKind::Joint:
                joints.push_back(entry);
                break;
            case ComponentKind::Constraint:
                constraints.push_back(entry);
                break;
            case ComponentKind::Muscle:
                muscles.push_back(entry);
                break;
            case ComponentKind::Force:
                forces.push_back(entry);
                break;
            case ComponentKind::Marker:
                markers.push_back(entry);
                break;
            case ComponentKind::Setting:
                settings.push_back(entry);
                break;
        }
    }
    for (const auto& c : built.coordinates()) {
        nlohmann::json entry = {{"name", c.name},
                                {"joint", c.joint},
                                {"value", built.getCoordinateValue(state, c.name)},
                                {"range", {c.rangeMin, c.rangeMax}},
                                {"prescribed", false}};
        if (c.isFollower()) entry["follows"] = {{"coordinate", c.follows}, {"ratio", c.ratio}};
        coordinates.push_back(entry);
    }
    out["bodies"] = bodies;
    out["joints"] = joints;
    out["coordinates"] = coordinates;
    out["constraints"] = constraints;
    out["muscles"] = muscles;
    out["forces"] = forces;
    out["markers"] = markers;
    out["settings"] = settings;
    for (const auto& c : model.components()) c->summarize(model, state, out);
    return out;
}

std::string formatSummary(const nlohmann::json& s) {
    std::ostringstream out;
    auto names = [](const nlohmann::json& list) {
        std::string text;
        for (const auto& e : list)
            text += (text.empty() ? "" : ", ") + e["name"].get<std::string>();
        return text.empty() ? std::string("(none)") : text;
    };
    out << "model        " << s["source"].get<std::string>() << '\n'
        << "bodies       " << s["bodies"].size() << ": " << names(s["bodies"]) << '\n'
        << "joints       " << s["joints"].size() << ": " << names(s["joints"]) << '\n'
        << "coordinates  " << s["coordinates"].size() << ": " << names(s["coordinates"]) << '\n'
        << "constraints  " << s["constraints"].size() << ": " << names(s["constraints"]) << " ("
        << s["constraint_equations"].get<int>() << " equations, error "
        << s["constraint_error"].get<double>() << ")\n"
        << "mobilities   " << s["mobilities"].get<int>() << '\n'
        << "independent degrees of freedom " << s["independent_dofs"].get<int>() << '\n'
        << "muscles      " << s["muscles"].size() << ": " << names(s["muscles"]) << '\n'
        << "forces       " << s["forces"].size() << ": " << names(s["forces"]) << '\n'
        << "markers      " << s["markers"].size() << ": " << names(s["markers"]) << '\n';
    return out.str();
}

}  // namespace handexo
