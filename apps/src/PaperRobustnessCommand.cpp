// handexo paper --robustness --out DIR: the paper's cases under every formulation its text leaves
// open (paper/PaperRobustness.h), each variant re-calibrated to the passive targets when its
// passive run moved, then the combinations the one-at-a-time results single out.

#include <chrono>
#include <cmath>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "Commands.h"
#include "PaperRuns.h"
#include "SessionPaths.h"
#include "handexo/base/AtomicFile.h"
#include "handexo/base/Diagnostics.h"
#include "handexo/base/XmlModel.h"
#include "handexo/paper/PaperRobustness.h"
#include "handexo/studies/RunBatch.h"
#include "handexo/studies/TargetFit.h"

namespace handexo::cli {

namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t) {
    return std::chrono::duration<double>(Clock::now() - t).count();
}

std::string number(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.4g", v);
    return b;
}

// Runs one variant: its passive run checked against the targets, a re-calibration when it moved,
// then its paper sweep.
class VariantRunner {
public:
    VariantRunner(std::string dir, int jobs, bool quiet, double maxWallTime,
                  std::vector<std::string> settings, std::vector<SummaryTarget> targets)
        : m_dir(std::move(dir)),
          m_jobs(jobs),
          m_quiet(quiet),
          m_maxWallTime(maxWallTime),
          m_settings(std::move(settings)),
          m_targets(std::move(targets)),
          m_passiveFile(modelsDir() + "/studies/paper_passive.xml") {}

    VariantOutcome run(const RobustnessVariant& v) {
        const auto start = Clock::now();
        VariantOutcome o;
        o.variant = v;
        // the variant's choices, then the user's --set (which change every case, so they win)
        std::vector<std::string> settings = v.settings;
        settings.insert(settings.end(), m_settings.begin(), m_settings.end());
        recalibrate(settings, o);
        settings.insert(settings.end(), o.calibration.begin(), o.calibration.end());
        const SweepPlan plan = planWith(v.sweep, settings);
        const SweepReport report =
            runWithBar(plan, m_dir + "/" + v.name, m_jobs, m_quiet, v.name, m_maxWallTime);
        o.runs += int(plan.cases.size()) - report.progress.skipped;
        o.cases = readPaperCases(plan, m_dir + "/" + v.name, true);
        o.claims = comparePaper(o.cases);
        o.seconds = secondsSince(start);
        if (!m_quiet)
            std::cerr << "robustness: " << v.name << " in " << number(o.seconds) << " s"
                      << (o.calibrationNote.empty() ? "" : " (" + o.calibrationNote + ")") << '\n';
        return o;
    }

private:
    // the variant's passive study and its summary at the study's own accuracy
    void recalibrate(const std::vector<std::string>& settings, VariantOutcome& o) const {
        ModelSpec passive = readModelFile(m_passiveFile, registry());
        applySettings(passive, settings);
        const RunBatch batch(passive, registry(), RunBatchOptions{1, {"time"}});
        const RunOutcome check = batch.run({{}}).front();
        o.runs += 1;
        if (!check.ok) {
            o.calibrationNote = "its passive run failed: " + check.error;
            return;
        }
        double worst = 0;
        for (const auto& t : m_targets)
            worst = std::max(worst, std::abs(check.run.summary.value(t.key, NAN) / t.value - 1));
        if (worst <= kRecalibrationTolerance) return;
        // a re-calibration of this variant to these targets done before is reused
        const std::string folder = m_dir + "/" + o.variant.name + "/calibration";
        if (reuseCalibration(folder, passive, worst, o)) return;
        TargetFitSettings fit;
        fit.parameters =
            parseStudyParameters(recalibrationParameters(), registry(), passive, "re-calibration");
        fit.targets = m_targets;
        fit.jobs = m_jobs;
        try {
            const TargetFitResult r = fitSummaryTargets(passive, m_passiveFile, fit, registry());
            writeTargetFit(r, m_passiveFile, folder);
            for (const auto& s : r.overlay) o.calibration.push_back(s.text());
            o.runs += r.runs;
            o.calibrationNote = note(r.reached(), worst, r.values);
        } catch (const std::exception& e) {
            o.calibrationNote = std::string("re-calibration failed, run as is: ") + e.what();
        }
    }

    static std::string note(bool reached, double worst, const std::vector<double>& values) {
        return std::string(reached ? "refitted" : "refit NOT reached") + " (passive off by " +
               number(100 * worst) + " %): damping " + number(values.at(0)) +
               " N m s/rad, ring station " + number(1000 * values.at(1)) + " mm";
    }

    // the fit in `folder` when it was made for these targets and parameters from this start
    bool reuseCalibration(const std::string& folder, const ModelSpec& passive, double worst,
                          VariantOutcome& o) const {
        std::ifstream in(folder + "/target_fit.json");
        if (!in) return false;
        try {
            const nlohmann::json j = nlohmann::json::parse(in);
            const auto parameters = parseStudyParameters(recalibrationParameters(), registry(),
                                                         passive, "re-calibration");
            if (j.at("targets").size() != m_targets.size() ||
                j.at("parameters").size() != parameters.size())
                return false;
            for (std::size_t i = 0; i < m_targets.size(); ++i)
                if (j["targets"][i].at("key") != m_targets[i].key ||
                    j["targets"][i].at("value").get<double>() != m_targets[i].value)
                    return false;
            std::vector<double> values;
            for (std::size_t i = 0; i < parameters.size(); ++i) {
                if (j["parameters"][i].at("name") != parameters[i].name() ||
                    j["parameters"][i].at("start").get<double>() !=
                        parameters[i].valueIn(registry(), passive))
                    return false;
                values.push_back(j["parameters"][i].at("value").get<double>());
            }
            for (const auto& s : j.at("overlay")) o.calibration.push_back(s.get<std::string>());
            o.calibrationNote = note(j.at("reached").get<bool>(), worst, values) + ", reused";
            return true;
        } catch (const std::exception&) {
            o.calibration.clear();
            return false;  // not a fit of ours: fit again
        }
    }

    std::string m_dir;
    int m_jobs;
    bool m_quiet;
    double m_maxWallTime;
    std::vector<std::string> m_settings;
    std::vector<SummaryTarget> m_targets;
    std::string m_passiveFile;
};

}  // namespace

void runPaperRobustness(const std::string& out, int jobs, bool quiet, double maxWallTime,
                        const std::vector<std::string>& settings) {
    const auto start = Clock::now();
    const std::string dir = out + "/robustness";
    // the baseline: the shipped model, its passive numbers the calibration targets of every
    // variant
    const SweepPlan basePlan = planWith(modelsDir() + "/studies/paper.xml", settings);
    const SweepReport baseReport =
        runWithBar(basePlan, dir + "/baseline", jobs, quiet, "baseline", maxWallTime);
    const std::vector<PaperCase> baseCases = readPaperCases(basePlan, dir + "/baseline", true);
    const std::vector<PaperClaim> baseClaims = comparePaper(baseCases);
    std::vector<SummaryTarget> targets;
    double threshold = 0.1;
    for (const auto& c : baseCases)
        if (c.mode == "passive") {
            if (c.status != "ok")
                throw InputError("robustness: the baseline's passive case did not run (" +
                                 c.status + ")");
            for (const auto& key : recalibrationKeys())
                targets.push_back({key, c.summary.at(key).get<double>()});
            threshold =
                c.summary.value("/parameters/study/oscillation_threshold"_json_pointer, threshold);
        }
    int runs = int(basePlan.cases.size()) - baseReport.progress.skipped;

    VariantRunner runner(dir, jobs, quiet, maxWallTime, settings, targets);
    std::vector<VariantOutcome> outcomes;
    for (const auto& v : robustnessVariants(modelsDir())) outcomes.push_back(runner.run(v));
    const std::size_t single = outcomes.size();
    for (const auto& v : singledOutCombinations(baseClaims, outcomes))
        outcomes.push_back(runner.run(v));

    std::string timing = "- baseline: " + std::to_string(basePlan.cases.size()) + " cases\n";
    for (const auto& o : outcomes) {
        runs += o.runs;
        timing += "- " + o.variant.name + ": " + std::to_string(o.runs) + " runs, " +
                  number(o.seconds) + " s\n";
    }
    const double seconds = secondsSince(start);
    timing += "\n" + std::to_string(single) + " one-at-a-time variants and " +
              std::to_string(outcomes.size() - single) + " combinations; " + std::to_string(runs) +
              " simulations (cases and re-calibration runs; reused cases "
              "not counted) in " +
              number(seconds) + " s with --jobs " + std::to_string(jobs) + ".\n";
    writeFileAtomically(dir + "/robustness.csv", robustnessCsv(baseClaims, outcomes));
    writeFileAtomically(dir + "/robustness_quantities.csv",
                        robustnessQuantitiesCsv(baseCases, outcomes));
    writeFileAtomically(dir + "/robustness.md", robustnessMarkdown(baseClaims, outcomes, timing));
    for (const auto& p : drawRobustnessFigures(dir, threshold))
        std::cerr << "handexo paper: " << p << '\n';
    if (!quiet)
        std::cerr << "\nrobustness: " << outcomes.size() << " variants, " << runs
                  << " simulations in " << number(seconds) << " s: " << dir
                  << "/robustness.md, robustness.csv, robustness_*.png\n";
}

}  // namespace handexo::cli
