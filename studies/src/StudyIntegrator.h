#pragma once
// The integrator a <Study> asks for.

#include <memory>

#include <Simbody.h>

#include "handexo/studies/StudySettings.h"

namespace handexo {

std::unique_ptr<SimTK::Integrator> makeStudyIntegrator(const SimTK::MultibodySystem& system,
                                                       const StudySettingsSpec& settings);

}  // namespace handexo
