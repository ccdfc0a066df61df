#pragma once
// Shared by the muscle tests: registries, the full hand model and pose setting.

#include <cstdio>
#include <memory>
#include <string>

#include "handexo/base/Registry.h"
#include "handexo/base/XmlModel.h"
#include "handexo/core/CoreTypes.h"
#include "handexo/core/Model.h"
#include "handexo/core/SystemBuilder.h"
#include "handexo/muscles/Muscle.h"
#include "handexo/muscles/MusclePath.h"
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

/// A model whose muscle "m" spans one coordinate "q", and m's path bound to it: the path at a
/// value and speed of q (the state realized to Velocity), its length and its geometry.
struct OneCoordinatePath {
    Registry registry;
    std::unique_ptr<Model> model;
    MusclePath path;
    OneCoordinatePath(const std::string& xml, Registry types)
        : registry(std::move(types)),
          model(buildModel(xml, registry)),
          path(model->findComponentAs<Muscle>("m")->bindPath(*model)) {}
    explicit OneCoordinatePath(const std::string& xml)
        : OneCoordinatePath(xml, muscleRegistry()) {}

    SimTK::State at(double q, double u = 0) const {
        SimTK::State s = model->initialState();
        setCoordinate(*model, s, "q", q);
        s.updU()[model->built().uIndex(s, "q")] = u;
        model->system().realize(s, SimTK::Stage::Velocity);
        return s;
    }
    double length(double q) const { return path.calcLength(at(q)); }
    PathGeometry geometry(double q, bool withSpeed = true) const {
        PathGeometry g;
        path.calcGeometry(at(q), g, withSpeed);
        return g;
    }
};

/// The generalized forces (one per u) of `muscle`'s force element alone at `state` (realized to
/// Velocity): J^T of its body forces plus its mobility forces.
inline SimTK::Vector muscleGeneralizedForces(const Model& model, const SimTK::State& state,
                                             const std::string& muscle) {
    const SimTK::Force& force =
        model.built().forces().getForce(model.built().forceIndex(muscle));
    SimTK::Vector_<SimTK::SpatialVec> bodyForces(model.matter().getNumBodies(),
                                                 SimTK::SpatialVec(SimTK::Vec3(0), SimTK::Vec3(0)));
    SimTK::Vector_<SimTK::Vec3> particleForces(0);
    SimTK::Vector mobilityForces(state.getNU(), 0.0);
    force.calcForceContribution(state, bodyForces, particleForces, mobilityForces);
    SimTK::Vector f;
    model.matter().multiplyBySystemJacobianTranspose(state, bodyForces, f);
    return f + mobilityForces;
}

/// `x` in the shortest text that reads back to it (for model text built in a test).
inline std::string number(double x) {
    char text[32];
    std::snprintf(text, sizeof text, "%.17g", x);
    return text;
}

}  // namespace handexo::test
