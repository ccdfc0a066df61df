#pragma once
// What handexo paper's modes share: a paper sweep with --set settings added to every case, run
// with a progress bar.

#include <string>
#include <vector>

#include "handexo/studies/ParametricStudy.h"
#include "handexo/studies/SweepPlan.h"

namespace handexo::cli {

/// The plan of sweep file `file`, with `settings` (COMPONENT.ATTRIBUTE=VALUE) added to every case.
SweepPlan planWith(const std::string& file, const std::vector<std::string>& settings);

/// Runs `plan` into `dir` on `jobs` threads, a progress bar labelled `label` unless `quiet`.
SweepReport runWithBar(const SweepPlan& plan, const std::string& dir, int jobs, bool quiet,
                       const std::string& label, double maxWallTime, bool states = false);

/// handexo paper --robustness (PaperRobustness.h): every variant's paper sweep into
/// OUT/robustness/VARIANT, then robustness.md, robustness.csv and the figures in OUT/robustness.
void runPaperRobustness(const std::string& out, int jobs, bool quiet, double maxWallTime,
                        const std::vector<std::string>& settings);

}  // namespace handexo::cli
