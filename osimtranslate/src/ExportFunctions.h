#pragma once
// A handexo <Function> (FunctionSpec) as the OpenSim function it came from (OsimFunction).

#include "handexo/core/FunctionSpec.h"
#include "handexo/opensim/OsimFunction.h"

namespace handexo::osimexport {

/// `f` as OpenSim's function of its type; a scale other than 1 as a MultiplierFunction of it.
OsimFunction exportFunction(const FunctionSpec& f);

}  // namespace handexo::osimexport
