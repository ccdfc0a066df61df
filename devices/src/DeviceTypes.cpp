#include "handexo/devices/DeviceTypes.h"

#include "handexo/base/Registry.h"
#include "handexo/devices/GearTrain.h"
#include "handexo/devices/LoadCell.h"
#include "handexo/devices/Motor.h"
#include "handexo/devices/RingBushing.h"

namespace handexo {

void registerDeviceTypes(Registry& r) {
    r.add<GearTrainSpec, GearTrain>(
        "meshing gears: coordinate constraints, or one mobility that the driven gears follow",
        GearTrain::attributes());
    r.add<MotorSpec, Motor>("servo torque with limit, damping and friction", Motor::attributes(),
                            Motor::outputs());
    r.add<RingBushingSpec, RingBushing>("tri-directional spring-damper between ring and finger",
                                        RingBushing::attributes(), RingBushing::outputs());
    r.add<LoadCellSpec, LoadCell>("tri-axial force sensor on a ring", LoadCell::attributes(),
                                  LoadCell::outputs());
}

}  // namespace handexo
