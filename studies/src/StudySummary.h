#pragma once
// The summary.json of a run, computed from its table.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "handexo/base/Table.h"

namespace handexo {

struct StudySummaryInputs {
    std::vector<std::string> muscles;  // in the table's activation_<muscle> columns
    std::vector<bool> flexor;          // group of each muscle
    int failures = 0;                  // frames whose load sharing did not converge
    double oscillationWindow = 0.15;   // s
    double oscillationThreshold = 0.1;
    double wallTime = 0;  // s
    /// the driven coordinate's speed column: the closing (>= 0) and opening (< 0) phases of the
    /// motion get their own peak ring force ("" for none)
    std::string drivenSpeedColumn;
};

/// High-frequency content of a signal: the RMS of its difference from a centred moving average
/// over `window` seconds, over the RMS of the signal itself (0 for a smooth signal; the motion's
/// own 0.67 Hz barely passes the average, oscillations of several Hz stay in the difference).
double oscillationIndex(const std::vector<double>& time, const std::vector<double>& signal,
                        double window);

nlohmann::json summarizeRun(const Table& table, const StudySummaryInputs& inputs);

}  // namespace handexo
