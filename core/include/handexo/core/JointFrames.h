#pragma once
/// \file
/// Simbody transforms of a joint's frames (include from .cpp files only: includes Simbody).

#include "handexo/core/Joint.h"
#include "handexo/core/Model.h"
#include "handexo/core/SystemBuilder.h"

namespace handexo {

template <class S>
CoordinateHandle JointOf<S>::bindCoordinate(const Model& model,
                                            const std::string& coordinate) const {
    return model.built().coordinateHandle(coordinate);
}

/// The outputs every joint offers for each of its coordinates: value and speed.
template <class J>
std::shared_ptr<const OutputTable> jointOutputs() {
    auto t = std::make_shared<OutputTable>();
    t->addPerCoordinate<J>(
        "value", "rad", OutputStage::Position, "the coordinate's angle",
        [](const CoordinateHandle& h, const SimTK::State& s) { return h.getValue(s); });
    t->addPerCoordinate<J>(
        "speed", "rad/s", OutputStage::Velocity, "its rate of change",
        [](const CoordinateHandle& h, const SimTK::State& s) { return h.getSpeed(s); });
    return t;
}

/// X_PF: the joint frame F in the parent frame P.
inline SimTK::Transform jointFrameInParent(const JointFrames& j) {
    return SimTK::Transform(bodyFixedXYZ(j.orientation_in_parent), toVec3(j.location_in_parent));
}

}  // namespace handexo
