#pragma once
/// \file
/// What a `<DeGrooteMuscle>` element says: Hill-type parameters, curve parameters, the path.

#include <string>
#include <vector>

#include "handexo/base/ComponentSpec.h"
#include "handexo/muscles/HillParameters.h"
#include "handexo/muscles/PathPointSpec.h"
#include "handexo/muscles/PathWrapSpec.h"

namespace handexo {

/// A musculotendon unit with De Groote et al. 2016's curves (DeGrooteCurves.h), fixed-width
/// pennation, rigid or compliant tendon. Its Hill parameters are HillMuscleSpec's, so a model
/// switches a muscle's curves by renaming its element.
struct DeGrooteMuscleSpec : SpecOf<DeGrooteMuscleSpec>, HillParameters {
    static constexpr const char* kTypeName = "DeGrooteMuscle";

    double max_contraction_velocity = 10;  ///< v_max, optimal fibre lengths per second (1/s)
    double passive_fiber_strain_at_one_norm_force = 0.6;  ///< e0 of the passive curve (-)
    double tendon_strain_at_one_norm_force = 0.049;       ///< eps0 of the tendon curve (-)
    std::vector<PathPointSpec> path_points;               ///< origin, via points, insertion (>= 2)
    std::vector<PathWrapSpec> path_wraps;                 ///< the wraps, applied in order
};

}  // namespace handexo
