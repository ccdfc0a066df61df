#pragma once
/// \file
/// The inspection summary `handexo validate` prints: bodies, joints, coordinates, constraints,
/// mobilities, independent degrees of freedom, muscles and forces, plus each component's own
/// describe() data, all at the model's initial state.

#include <nlohmann/json_fwd.hpp>
#include <string>

namespace handexo {

class Model;

/// The summary as JSON (SI units, radians).
nlohmann::json summarizeModel(const Model& model);
/// The same summary as readable text.
std::string formatSummary(const nlohmann::json& summary);

}  // namespace handexo
