#pragma once
/// \file
/// One point of a muscle path, as `<PathPoint body="..." location="x y z"/>` gives it.

#include <string>

#include "handexo/base/ComponentSpec.h"

namespace handexo {

/// One point of a muscle path, fixed on a body.
struct PathPointSpec : Record {
    std::string body;        ///< body the point is fixed on (or "ground")
    Vec3 location{0, 0, 0};  ///< p_Bo_P, m, in the body frame B
};

}  // namespace handexo
