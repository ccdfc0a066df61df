#include "handexo/core/ModelOutputs.h"

#include <algorithm>

#include "handexo/core/Model.h"

namespace handexo {

std::vector<BoundOutput> bindOutputs(const Model& model, const Component& component) {
    return model.registry().get(component.typeName()).outputs->bind(component, model);
}

std::vector<BoundOutput> bindAllOutputs(const Model& model) {
    std::vector<BoundOutput> all;
    for (const auto& c : model.components())
        for (auto& b : bindOutputs(model, *c)) all.push_back(std::move(b));
    return all;
}

namespace {
// the component that owns `owner`'s outputs: the component itself, or a coordinate's joint
const Component* ownerComponent(const Model& model, const std::string& owner) {
    if (const Component* c = model.findComponent(owner)) return c;
    for (const auto& c : model.components()) {
        const auto coordinates = c->providedCoordinates();
        if (std::find(coordinates.begin(), coordinates.end(), owner) != coordinates.end())
            return c.get();
    }
    return nullptr;
}
}  // namespace

std::vector<BoundOutput> bindOutputsOf(const Model& model, const std::string& owner) {
    std::vector<BoundOutput> mine;
    if (const Component* c = ownerComponent(model, owner))
        for (auto& b : bindOutputs(model, *c))
            if (b.owner == owner) mine.push_back(std::move(b));
    return mine;
}

BoundOutput bindOutput(const Model& model, const std::string& path, const SourceLocation& where,
                       const std::string& type, const std::string& name) {
    const auto dot = path.find('.');
    if (dot != std::string::npos)
        for (auto& b : bindOutputsOf(model, path.substr(0, dot)))
            if (b.name == path.substr(dot + 1)) return std::move(b);
    std::vector<std::string> paths;
    for (const auto& b : bindAllOutputs(model)) paths.push_back(b.path());
    std::string message = "no output '" + path + "'";
    if (dot == std::string::npos) message += " (expected COMPONENT.OUTPUT, e.g. motor.angle)";
    const std::string guess = closestName(path, paths);
    if (!guess.empty()) message += "; did you mean '" + guess + "'?";
    throw InputError(where, type, name, message + " (handexo validate FILE --json lists them)");
}

}  // namespace handexo
