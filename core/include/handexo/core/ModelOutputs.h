#pragma once
/// \file
/// Finding the declared outputs (base/Output.h) of a built model by path, OWNER.NAME.

#include <string>
#include <vector>

#include "handexo/base/Diagnostics.h"
#include "handexo/base/Output.h"

namespace handexo {

class Model;

/// The outputs of `component` in `model`, bound, in declaration order.
std::vector<BoundOutput> bindOutputs(const Model& model, const Component& component);
/// Every output of every component of `model`, bound, in component order.
std::vector<BoundOutput> bindAllOutputs(const Model& model);

/// The output at `path` (`COMPONENT.OUTPUT`, or `COORDINATE.OUTPUT` for a joint's coordinate
/// outputs). Throws InputError at `where`, attributed to `type` '`name`' (the element that named
/// it), with the closest existing path, when there is no such output.
BoundOutput bindOutput(const Model& model, const std::string& path, const SourceLocation& where,
                       const std::string& type, const std::string& name);
/// Every output of owner `owner` (a component, or a coordinate); empty when it has none.
std::vector<BoundOutput> bindOutputsOf(const Model& model, const std::string& owner);

}  // namespace handexo
