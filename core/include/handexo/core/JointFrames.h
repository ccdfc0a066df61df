#pragma once
/// \file
/// Simbody transforms of a joint's frames (include from .cpp files only: includes Simbody).

#include "handexo/core/Joint.h"
#include "handexo/core/SystemBuilder.h"

namespace handexo {

/// X_PF: the joint frame F in the parent frame P.
inline SimTK::Transform jointFrameInParent(const JointFrames& j) {
    return SimTK::Transform(bodyFixedXYZ(j.orientation_in_parent), toVec3(j.location_in_parent));
}

}  // namespace handexo
