#pragma once
/// \file
/// What a `<HillMuscle>` element says: Hill-type parameters, curve parameters and the path points.

#include <string>
#include <vector>

#include "handexo/base/ComponentSpec.h"
#include "handexo/muscles/HillParameters.h"
#include "handexo/muscles/PathPointSpec.h"
#include "handexo/muscles/PathWrapSpec.h"
#include "handexo/muscles/ThelenCurves.h"

namespace handexo {

/// A Hill-type musculotendon unit (Thelen 2003 curves, fixed-width pennation).
struct HillMuscleSpec : SpecOf<HillMuscleSpec>, HillParameters, ThelenParameters {
    static constexpr const char* kTypeName = "HillMuscle";
    std::vector<PathPointSpec> path_points;  ///< origin, via points, insertion (>= 2)
    std::vector<PathWrapSpec> path_wraps;    ///< the wraps, applied in order
};

}  // namespace handexo
