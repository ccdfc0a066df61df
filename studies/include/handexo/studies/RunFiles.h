#pragma once
/// \file
/// The files of one study run: `timeseries.csv`, `timeseries.sto` and `summary.json`.

#include <string>

#include "handexo/studies/HybridStudy.h"

namespace handexo {

/// Writes `run` into folder `dir` (created if needed), each file atomically and summary.json
/// last, so a folder with a summary.json holds a complete run. `sto`: also timeseries.sto.
void writeRunFiles(const StudyRun& run, const std::string& dir, bool sto = true);

/// summary.json of a run folder; throws InputError naming the file when unreadable.
nlohmann::json readRunSummary(const std::string& dir);

}  // namespace handexo
