#pragma once
/// \file
/// What a `<DeGrooteMuscle>` element says: Hill-type parameters, curve parameters, the path.

#include <string>
#include <vector>

#include "handexo/base/ComponentSpec.h"
#include "handexo/muscles/PathPointSpec.h"

namespace handexo {

/// A musculotendon unit with De Groote et al. 2016's curves (DeGrooteCurves.h), fixed-width
/// pennation, rigid or compliant tendon. The first five members match HillMuscleSpec's, so a model
/// switches a muscle's curves by renaming its element.
struct DeGrooteMuscleSpec : SpecOf<DeGrooteMuscleSpec> {
    static constexpr const char* kTypeName = "DeGrooteMuscle";
    static constexpr const char* kRigid = "rigid";
    static constexpr const char* kCompliant = "compliant";

    double max_isometric_force = 0;        ///< F0, N, > 0
    double optimal_fiber_length = 0;       ///< l_opt, m, > 0
    double tendon_slack_length = 0;        ///< l_ts, m, > 0
    double pennation_angle = 0;            ///< alpha0 at l_opt, rad, in [0, pi/2)
    double max_contraction_velocity = 10;  ///< v_max, optimal fibre lengths per second (1/s)
    double passive_fiber_strain_at_one_norm_force = 0.6;  ///< e0 of the passive curve (-)
    double tendon_strain_at_one_norm_force = 0.049;       ///< eps0 of the tendon curve (-)
    std::string tendon = kRigid;  ///< "rigid" (l_T = l_ts) or "compliant" (static equilibrium)
    std::vector<PathPointSpec> path_points;  ///< origin, via points, insertion (>= 2)
};

}  // namespace handexo
