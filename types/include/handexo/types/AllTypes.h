#pragma once
/// \file
/// Every component type of every handexo library, in one registry: what the command line reads
/// files with, what the tests and fuzzers use, and what a program of one's own usually wants.
/// Each library registers its own types (register<Library>Types); this is the one list of them.

namespace handexo {

class Registry;

/// core, muscles, devices, controllers, study, analyses and batch types, in that order, and the
/// `.osim` include format (osimtranslate/OsimInclude.h).
void registerAllTypes(Registry& registry);

/// A registry holding every type (registerAllTypes).
Registry allTypes();

}  // namespace handexo
