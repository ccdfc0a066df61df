#pragma once
/// \file
/// What a `<HillMuscle>` element says: Hill-type parameters, curve parameters and the path points.

#include <string>
#include <vector>

#include "handexo/base/ComponentSpec.h"
#include "handexo/muscles/PathPointSpec.h"
#include "handexo/muscles/ThelenCurves.h"

namespace handexo {

/// A Hill-type musculotendon unit (Thelen 2003 curves, fixed-width pennation).
struct HillMuscleSpec : SpecOf<HillMuscleSpec>, ThelenParameters {
    static constexpr const char* kTypeName = "HillMuscle";
    static constexpr const char* kRigid = "rigid";
    static constexpr const char* kCompliant = "compliant";

    double max_isometric_force = 0;   ///< F0, N, > 0
    double optimal_fiber_length = 0;  ///< l_opt, m, > 0
    double tendon_slack_length = 0;   ///< l_ts, m, > 0
    double pennation_angle = 0;       ///< alpha0 at l_opt, rad, in [0, pi/2)
    std::string tendon = kRigid;      ///< "rigid" (l_T = l_ts) or "compliant" (static equilibrium)
    std::vector<PathPointSpec> path_points;  ///< origin, via points, insertion (>= 2)
};

}  // namespace handexo
