#include "handexo/types/AllTypes.h"

#include "handexo/analyses/AnalysisTypes.h"
#include "handexo/base/Registry.h"
#include "handexo/batch/BatchTypes.h"
#include "handexo/controllers/Controllers.h"
#include "handexo/core/CoreTypes.h"
#include "handexo/devices/DeviceTypes.h"
#include "handexo/muscles/MuscleTypes.h"
#include "handexo/osimtranslate/OsimInclude.h"
#include "handexo/study/StudyTypes.h"

namespace handexo {

void registerAllTypes(Registry& r) {
    registerCoreTypes(r);
    registerMuscleTypes(r);
    registerDeviceTypes(r);
    registerControllerTypes(r);
    registerStudyTypes(r);
    registerAnalysisTypes(r);
    registerBatchTypes(r);
    registerOsimInclude(r);
}

Registry allTypes() {
    Registry r;
    registerAllTypes(r);
    return r;
}

}  // namespace handexo
