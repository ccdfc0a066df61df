#pragma once
/// \file
/// Registration of the study elements, and of every type handexo knows.

namespace handexo {

class Registry;

/// Study, LoadSharing, PrescribedCoordinate.
void registerStudyTypes(Registry& registry);

/// Every component type of every handexo library: core, muscles, devices, controllers, studies.
/// What the command line reads files with; a program of one's own usually wants the same.
void registerAllTypes(Registry& registry);

}  // namespace handexo
