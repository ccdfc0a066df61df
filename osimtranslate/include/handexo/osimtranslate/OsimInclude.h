#pragma once
/// \file
/// `<include file="X.osim"/>` in a handexo model file: the `.osim` is read and translated
/// (ImportOsim.h) in place of a handexo file, so a study can take a lab's OpenSim model and add
/// the exoskeleton. The translation's notes become the model's warnings (ModelSpec::warnings).

namespace handexo {

class Registry;

/// Registers the `.osim` include format in `registry` (base/Registry.h, IncludeFormat).
void registerOsimInclude(Registry& registry);

}  // namespace handexo
