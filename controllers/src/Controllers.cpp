#include "handexo/controllers/Controllers.h"

#include "handexo/base/PhysicalLimits.h"
#include "handexo/base/Registry.h"

namespace handexo {

namespace {

std::shared_ptr<const AttributeTable> passiveAttributes() {
    auto t = AttributeTable::forRecord<PassiveControllerSpec>();
    addControllerAttributes<PassiveControllerSpec>(*t);
    return t;
}

std::shared_ptr<const AttributeTable> pdAttributes() {
    using S = PDControllerSpec;
    auto t = AttributeTable::forRecord<S>();
    addControllerAttributes<S>(*t);
    t->real("kp", &S::kp)
        .unit("N*m/rad")
        .bounds(Bounds::closed(0, limits::kRotationalStiffness))
        .inState()
        .doc("proportional gain");
    t->real("kd", &S::kd)
        .unit("N*m*s/rad")
        .bounds(Bounds::closed(0, limits::kRotationalDamping))
        .inState()
        .doc("derivative gain");
    t->angle("target_angle", &S::target_angle)
        .bounds(Bounds::within(limits::kAngle))
        .inState()
        .doc("desired motor angle theta_d");
    return t;
}

// AdmittanceController's and RingAdmittanceController's: the same parameters
template <class S>
std::shared_ptr<const AttributeTable> admittanceAttributes() {
    std::shared_ptr<AttributeTable> t = AttributeTable::forRecord<S>();
    addControllerAttributes<S>(*t);
    // below a milligram the virtual point's x'' = F/m outruns any integrator step; a huge mass
    // only divides (it holds the point where it starts)
    t->real<S>("m", &S::m)
        .unit("kg")
        .bounds(Bounds::closed(1e-6, 1e12))
        .inState()
        .doc("virtual end-effector mass");
    t->real<S>("c", &S::c)
        .unit("N*s/m")
        .bounds(Bounds::closed(0, limits::kDamping))
        .inState()
        .doc("virtual end-effector damping");
    t->real<S>("kp", &S::kp)
        .unit("N*m/rad")
        .bounds(Bounds::closed(0, limits::kRotationalStiffness))
        .inState()
        .doc("proportional gain");
    t->real<S>("kd", &S::kd)
        .unit("N*m*s/rad")
        .bounds(Bounds::closed(0, limits::kRotationalDamping))
        .inState()
        .doc("derivative gain");
    return t;
}

}  // namespace

void registerControllerTypes(Registry& r) {
    r.add<PassiveControllerSpec, PassiveController>(
        "zero motor torque (passive mode)", passiveAttributes(), PassiveController::outputs());
    r.add<PDControllerSpec, PDController>("PD law towards a given motor angle (eq. 1)",
                                          pdAttributes(), PDController::outputs());
    r.add<AdmittanceControllerSpec, AdmittanceController>(
        "virtual mass driven by the ring force, IK, then eq. 1",
        admittanceAttributes<AdmittanceControllerSpec>(), AdmittanceController::outputs());
    r.add<RingAdmittanceControllerSpec, RingAdmittanceController>(
        "virtual mass on the ring's path driven by the tangential ring force, then eq. 1",
        admittanceAttributes<RingAdmittanceControllerSpec>(), RingAdmittanceController::outputs());
}

}  // namespace handexo
