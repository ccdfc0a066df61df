#pragma once
/// \file
/// Which of the paper's conclusions are robust (handexo paper --robustness): its 17 statements
/// (PaperReport.h) under every formulation its text allows. The paper leaves open the shape of the
/// finger's motion, whether the virtual mass moves in 3D or along the ring's path, a continuous or
/// a 155 Hz sampled loop with its sensor delay, a raw or a filtered ring force, how the motor's
/// passive damping splits into viscous and Coulomb friction, and the estimated geometry. Each
/// variant changes one of them from the baseline (models/studies/paper.xml as shipped); a variant
/// whose passive run misses the baseline's by more than kRecalibrationTolerance is first
/// re-calibrated (TargetFit.h: the motor's damping and the index ring's station refitted to the
/// baseline's passive peak ring force and motor angle, the only calibration targets), so that every
/// variant starts from the paper's passive numbers. Combinations of variants are then singled out
/// by the one-at-a-time results.

#include <string>
#include <vector>

#include "handexo/paper/PaperReport.h"

namespace handexo {

struct RobustnessVariant {
    std::string name;         ///< file-name safe: a column of robustness.csv
    std::string family;       ///< motion | admittance | loop | friction | geometry | combination
    std::string description;  ///< what it changes, and what the paper says about the choice
    std::string sweep;        ///< the paper sweep file it runs (absolute)
    std::vector<std::string> settings;  ///< COMPONENT.ATTRIBUTE=VALUE, added to every case
};

/// The one-at-a-time variants, with the sweep files in `modelsDir`/studies.
std::vector<RobustnessVariant> robustnessVariants(const std::string& modelsDir);

/// A variant whose passive peak ring force or motor angle differs from the baseline's by more than
/// this (relative) is re-calibrated before its cases run.
constexpr double kRecalibrationTolerance = 2e-3;

/// The parameters a re-calibration fits and the summary keys it matches.
std::string recalibrationParameters();         ///< "motor.damping,index_ring.ring_location.x"
std::vector<std::string> recalibrationKeys();  ///< peak_ring_force_z, peak_motor_angle_deg

/// One variant's outcome.
struct VariantOutcome {
    RobustnessVariant variant;
    std::vector<PaperCase> cases;
    std::vector<PaperClaim> claims;        ///< comparePaper(cases)
    std::vector<std::string> calibration;  ///< the refitted settings ("" when not recalibrated)
    std::string calibrationNote;           ///< e.g. "reached: damping 0.08, station 0.057"
    double seconds = 0;                    ///< wall time of its runs (and re-calibration)
    int runs = 0;                          ///< simulations it took
};

/// Cell of the robustness table: "yes", "no" or "n/a".
std::string verdict(const PaperClaim& claim);

/// The combinations the one-at-a-time `outcomes` single out, given the `baseline` statements:
/// per family the variant that turns the most of the baseline's failing statements into holding
/// ones (a "fixer") and the one that turns the most holding statements into failing ones (a
/// "breaker"); then every fixer together, every breaker together and each pair of fixers of two
/// families. At most `limit`, none that is a single variant or repeats another.
std::vector<RobustnessVariant> singledOutCombinations(const std::vector<PaperClaim>& baseline,
                                                      const std::vector<VariantOutcome>& outcomes,
                                                      std::size_t limit = 4);

/// robustness.csv: a row per statement, columns `statement`, `baseline` and one per variant.
std::string robustnessCsv(const std::vector<PaperClaim>& baseline,
                          const std::vector<VariantOutcome>& outcomes);

/// robustness_quantities.csv: a row per variant (baseline first) with the numbers behind the
/// statement families: the best case's peak force reduction (over the cycle, closing), the
/// oscillation index of the cases the paper calls oscillating and the largest of those it calls
/// calm (a diverged case: NaN, with `unstable_*` 1), the activation changes from passive (%).
std::string robustnessQuantitiesCsv(const std::vector<PaperCase>& baseline,
                                    const std::vector<VariantOutcome>& outcomes);

/// robustness.md: the variants, the table, and per statement whether it is robust.
std::string robustnessMarkdown(const std::vector<PaperClaim>& baseline,
                               const std::vector<VariantOutcome>& outcomes,
                               const std::string& timing);

/// DIR/robustness_{force,oscillation,activation}.{gp,png,svg} from DIR/robustness_quantities.csv,
/// the paper's values marked. Returns the problems (gnuplot missing or failing).
std::vector<std::string> drawRobustnessFigures(const std::string& dir, double oscillationThreshold);

}  // namespace handexo
