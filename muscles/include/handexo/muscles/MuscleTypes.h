#pragma once
/// \file
/// Registration of the muscle component types.

namespace handexo {

class Registry;

/// HillMuscle, DeGrooteMuscle.
void registerMuscleTypes(Registry& registry);

}  // namespace handexo
