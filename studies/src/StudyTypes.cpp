#include "handexo/studies/StudyTypes.h"

#include "handexo/base/Registry.h"
#include "handexo/controllers/Controllers.h"
#include "handexo/core/CoreTypes.h"
#include "handexo/devices/DeviceTypes.h"
#include "handexo/muscles/MuscleTypes.h"
#include "handexo/studies/LoadSharingSettings.h"
#include "handexo/studies/MotorWork.h"
#include "handexo/studies/PrescribedCoordinate.h"
#include "handexo/studies/Report.h"
#include "handexo/studies/StudySettings.h"
#include "handexo/studies/Sweep.h"

namespace handexo {

void registerStudyTypes(Registry& r) {
    r.add<StudySettingsSpec, StudySettings>("duration, reporting and integrator of a study",
                                            StudySettings::attributes());
    r.add<LoadSharingSettingsSpec, LoadSharingSettings>(
        "muscle load sharing (paper eq. 3) at every frame", LoadSharingSettings::attributes());
    r.add<PrescribedCoordinateSpec, PrescribedCoordinate>(
        "drives a coordinate along a trajectory (an ID joint)", PrescribedCoordinate::attributes());
    r.add<ReportSpec, Report>("what a run records: outputs by COMPONENT.OUTPUT, every interval",
                              Report::attributes());
    r.add<MotorWorkSpec, MotorWork>(
        "analysis: power and work of the motor on the exoskeleton and the rings on the fingers",
        MotorWork::attributes());
    r.add<SweepSpec, Sweep>("a parametric study over study files (a sweep file's one element)",
                            Sweep::attributes());
}

void registerAllTypes(Registry& r) {
    registerCoreTypes(r);
    registerMuscleTypes(r);
    registerDeviceTypes(r);
    registerControllerTypes(r);
    registerStudyTypes(r);
}

}  // namespace handexo
