#pragma once
// Shared by the muscle tests: registries, the full hand model and pose setting.

#include <memory>
#include <string>

#include "handexo/base/Registry.h"
#include "handexo/base/XmlModel.h"
#include "handexo/core/CoreTypes.h"
#include "handexo/core/Model.h"
#include "handexo/core/SystemBuilder.h"
#include "handexo/muscles/MuscleTypes.h"

namespace handexo::test {

inline Registry muscleRegistry() {
    Registry r;
    registerCoreTypes(r);
    registerMuscleTypes(r);
    return r;
}

/// A model built from `xml` (a whole <handexo> document); the registry must outlive the model.
inline std::unique_ptr<Model> buildModel(const std::string& xml, const Registry& registry,
                                         const std::string& file = "test.xml") {
    return std::make_unique<Model>(readModelString(xml, registry, file), registry);
}

inline std::unique_ptr<Model> loadHand(const Registry& registry) {
    return std::make_unique<Model>(
        readModelFile(std::string(HANDEXO_MODELS_DIR) + "/hand.xml", registry), registry);
}

/// Sets coordinate `name` (rad) in `state`; realize afterwards.
inline void setCoordinate(const Model& model, SimTK::State& state, const std::string& name,
                          double value) {
    state.updQ()[model.built().qIndex(state, name)] = value;
}

inline double deg(double degrees) {
    return degrees * SimTK::Pi / 180.0;
}

}  // namespace handexo::test
