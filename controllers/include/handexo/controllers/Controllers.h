#pragma once
/// \file
/// The controllers of the paper (section 2.2-2.3), an admittance variant, and their registration.

#include "handexo/controllers/Controller.h"

namespace handexo {

class Registry;

/// Passive mode: zero torque; the exoskeleton feels only the motor's damping and friction.
struct PassiveControllerSpec : SpecOf<PassiveControllerSpec>, ControllerFields {
    static constexpr const char* kTypeName = "PassiveController";
};
using PassiveController = ControllerOf<PassiveControllerSpec, PassiveLaw>;

/// Paper eq. 1 towards a given motor angle.
struct PDControllerSpec : SpecOf<PDControllerSpec>, ControllerFields {
    static constexpr const char* kTypeName = "PDController";
    double kp = 1;            ///< N*m/rad
    double kd = 0;            ///< N*m*s/rad
    double target_angle = 0;  ///< theta_d, rad
};
using PDController = ControllerOf<PDControllerSpec, PDLaw>;

/// The parameters of both admittance laws (AdmittanceLaw, RingAdmittanceLaw).
struct AdmittanceParameters {
    double m = 0.01;  ///< virtual mass, kg
    double c = 0.01;  ///< virtual damping, N*s/m
    double kp = 1;    ///< N*m/rad
    double kd = 0;    ///< N*m*s/rad
};

/// Virtual end-effector mass driven by the ring force, inverse kinematics, eq. 1.
struct AdmittanceControllerSpec : SpecOf<AdmittanceControllerSpec>,
                                  ControllerFields,
                                  AdmittanceParameters {
    static constexpr const char* kTypeName = "AdmittanceController";
};
using AdmittanceController = ControllerOf<AdmittanceControllerSpec, AdmittanceLaw>;

/// The admittance controller with the virtual mass on the ring's path, driven by the tangential
/// ring force (RingAdmittanceLaw: the paper does not say whether its virtual mass moves in 3D or
/// along the path); the same parameters as AdmittanceController.
struct RingAdmittanceControllerSpec : SpecOf<RingAdmittanceControllerSpec>,
                                      ControllerFields,
                                      AdmittanceParameters {
    static constexpr const char* kTypeName = "RingAdmittanceController";
};
using RingAdmittanceController = ControllerOf<RingAdmittanceControllerSpec, RingAdmittanceLaw>;

/// PassiveController, PDController, AdmittanceController, RingAdmittanceController.
void registerControllerTypes(Registry& registry);

}  // namespace handexo
