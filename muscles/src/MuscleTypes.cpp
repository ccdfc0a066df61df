#include "handexo/muscles/MuscleTypes.h"

#include "handexo/base/Registry.h"
#include "handexo/muscles/DeGrooteMuscle.h"
#include "handexo/muscles/HillMuscle.h"

namespace handexo {

void registerMuscleTypes(Registry& r) {
    r.add<HillMuscleSpec, HillMuscle>(
        "Hill-type muscle (Thelen 2003) on a via-point path; applies a State-held tension",
        HillMuscle::attributes(), HillMuscle::outputs());
    r.add<DeGrooteMuscleSpec, DeGrooteMuscle>(
        "muscle with De Groote et al. 2016's smooth curves on a via-point path, rigid or compliant "
        "tendon",
        DeGrooteMuscle::attributes(), DeGrooteMuscle::outputs());
}

}  // namespace handexo
