#pragma once
// An OpenSim function (OsimFunction) as a handexo <Function> (FunctionSpec).

#include <string>

#include "handexo/core/FunctionSpec.h"
#include "handexo/opensim/OsimFunction.h"

namespace handexo::osimport {

/// The FunctionSpec of `f`, at f.where: a MultiplierFunction becomes its function with the scales
/// multiplied. Throws InputError at f.where for what handexo cannot evaluate (a GCVSpline that
/// smooths, a MultiplierFunction without its function) or data checkOsimFunction rejects;
/// `user` names the element that holds it ("CustomJoint 'knee' rotation1").
FunctionSpec importFunction(const OsimFunction& f, const std::string& user);

}  // namespace handexo::osimport
