#include "handexo/studies/Tuning.h"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <limits>
#include <memory>

#include "handexo/base/Diagnostics.h"
#include "handexo/base/Registry.h"
#include "handexo/base/XmlModel.h"
#include "handexo/studies/RunBatch.h"

namespace handexo {

namespace {

namespace fs = std::filesystem;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double numberOf(const Registry& registry, const ComponentSpec& spec, const std::string& name) {
    const Attribute* a = registry.get(spec.typeName()).attributes->find(name);
    return a ? a->numbers(spec).at(0) : kNaN;
}

// how a point is checked: the gains scaled, or more samples of sensor delay
struct Check {
    std::string name;
    double gainFactor = 1;
    int extraSamples = 0;
};

// a run's violation of one constraint (<= 0: met), and why it is not met
double violationOf(const SummaryConstraint& c, const nlohmann::json& summary, double threshold,
                   std::string& why) {
    if (!summary.contains(c.key)) {
        why = "no summary key '" + c.key + "'";
        return 1;
    }
    const nlohmann::json& v = summary[c.key];
    double violation = 0;
    if (c.key == "oscillating" && summary.contains("oscillation_index") && threshold > 0) {
        const double index = summary["oscillation_index"].get<double>();
        violation = c.kind == SummaryConstraint::Kind::IsFalse ? (index - threshold) / threshold
                                                               : (threshold - index) / threshold;
        // the flag decides; the index says how far
        const bool flag = v.get<bool>();
        const bool wanted = c.kind == SummaryConstraint::Kind::IsTrue;
        if (flag == wanted)
            violation = std::min(violation, 0.0);
        else
            violation = std::max(violation, 1e-9);
    } else if (c.kind == SummaryConstraint::Kind::IsTrue ||
               c.kind == SummaryConstraint::Kind::IsFalse) {
        const bool wanted = c.kind == SummaryConstraint::Kind::IsTrue;
        const bool flag = v.is_boolean() ? v.get<bool>() : v.get<double>() != 0;
        violation = flag == wanted ? -1 : 1;
    } else {
        const double x = v.get<double>();
        const double scale = std::max(std::abs(c.value), 1e-12);
        violation = c.kind == SummaryConstraint::Kind::AtMost ? (x - c.value) / scale
                                                              : (c.value - x) / scale;
    }
    if (violation > 0) why = c.text + " fails (" + v.dump() + ")";
    return violation;
}

// every scenario x check of one point (its settings `point`, its gains' values `gainValues`)
std::vector<TuneRun> runChecks(const RunBatch& batch, const TuneSettings& s,
                               const std::vector<SweepSetting>& point,
                               const std::vector<StudyParameter>& gains,
                               const std::vector<double>& gainValues,
                               const std::vector<Check>& checks, double delay, double sampleRate,
                               double threshold) {
    const Registry& registry = batch.registry();
    std::vector<std::vector<SweepSetting>> cases;
    std::vector<TuneRun> runs;
    for (std::size_t sc = 0; sc < s.scenarios.size(); ++sc)
        for (const Check& c : checks) {
            std::vector<SweepSetting> settings = s.scenarios[sc].settings;
            settings.insert(settings.end(), point.begin(), point.end());
            if (c.gainFactor != 1 && !gains.empty()) {
                std::vector<double> scaled = gainValues;
                for (auto& v : scaled) v *= c.gainFactor;
                for (auto& p : parameterSettings(gains, scaled, registry, batch.study()))
                    settings.push_back(p);
            }
            if (c.extraSamples > 0)
                settings.push_back(
                    {s.controller, "delay", exactText(delay + c.extraSamples / sampleRate)});
            cases.push_back(settings);
            TuneRun r;
            r.scenario = int(sc);
            r.check = c.name;
            runs.push_back(r);
        }
    const auto outcomes = batch.run(cases);
    for (std::size_t k = 0; k < outcomes.size(); ++k) {
        TuneRun& r = runs[k];
        r.ok = outcomes[k].ok;
        r.objective = kNaN;
        if (!r.ok) {
            r.error = outcomes[k].error;
            r.violation = 1;
            continue;
        }
        const nlohmann::json& summary = outcomes[k].run.summary;
        if (summary.contains(s.objective) && summary[s.objective].is_number())
            r.objective = summary[s.objective].get<double>();
        else if (summary.contains(s.objective) && summary[s.objective].is_boolean())
            r.objective = summary[s.objective].get<bool>();
        else
            throw InputError("--objective '" + s.objective +
                             "': not a number in the runs' summary.json");
        r.oscillationIndex = summary.value("oscillation_index", kNaN);
        r.violation = -std::numeric_limits<double>::infinity();
        for (const auto& c : s.constraints) {
            std::string why;
            const double v = violationOf(c, summary, threshold, why);
            if (v > r.violation) {
                r.violation = v;
                if (v > 0) r.error = why;
            }
        }
    }
    return runs;
}

// the runs of a point as one evaluation: the worst nominal objective, the worst violation
TuneEvaluation summarizeRuns(const TuneSettings& s, const std::vector<TuneRun>& runs) {
    TuneEvaluation e;
    e.perScenario.assign(s.scenarios.size(), kNaN);
    e.violation = -std::numeric_limits<double>::infinity();
    e.objective = s.maximize ? std::numeric_limits<double>::infinity()
                             : -std::numeric_limits<double>::infinity();
    for (const TuneRun& r : runs) {
        if (r.check == "nominal") {
            e.perScenario[r.scenario] = r.objective;
            e.objective = std::isnan(r.objective) || std::isnan(e.objective) ? kNaN
                          : s.maximize ? std::min(e.objective, r.objective)
                                       : std::max(e.objective, r.objective);
        }
        e.violation = std::max(e.violation, r.violation);
        if (r.violation > 0)
            e.failing.push_back(s.scenarios[r.scenario].name + ", " + r.check + ": " + r.error);
    }
    e.feasible = std::isfinite(e.objective) && e.violation <= 0;
    return e;
}

}  // namespace

SummaryConstraint parseSummaryConstraint(const std::string& text, const std::string& what) {
    SummaryConstraint c;
    c.text = text;
    auto fail = [&]() -> SummaryConstraint {
        throw InputError(what + " '" + text +
                         "': expected KEY=true, KEY=false, KEY<=NUMBER or KEY>=NUMBER");
    };
    std::size_t at = text.find("<=");
    std::string op = "<=";
    if (at == std::string::npos) at = text.find(">="), op = ">=";
    if (at == std::string::npos) at = text.find('='), op = "=";
    if (at == std::string::npos || at == 0) return fail();
    c.key = text.substr(0, at);
    const std::string value = text.substr(at + op.size());
    if (op == "=" && (value == "true" || value == "false")) {
        c.kind =
            value == "true" ? SummaryConstraint::Kind::IsTrue : SummaryConstraint::Kind::IsFalse;
        return c;
    }
    char* end = nullptr;
    c.value = std::strtod(value.c_str(), &end);
    if (value.empty() || *end || op == "=") return fail();
    c.kind = op == "<=" ? SummaryConstraint::Kind::AtMost : SummaryConstraint::Kind::AtLeast;
    return c;
}

TuneResult tune(const ModelSpec& study, const std::string& studyFile,
                const std::vector<SweepSetting>& fixed, const TuneSettings& given,
                const Registry& registry) {
    using Clock = std::chrono::steady_clock;
    const auto wallStart = Clock::now();
    TuneResult out;
    out.studyFile = studyFile;
    out.fixed = fixed;
    out.settings = given;
    TuneSettings& s = out.settings;
    if (s.parameters.empty()) throw InputError("--vary: no parameter");
    if (s.scenarios.empty()) s.scenarios = combineScenarios({});
    if (s.constraints.empty()) s.constraints = {parseSummaryConstraint("oscillating=false", "")};
    if (!(s.margin >= 1)) throw InputError("--margin must be >= 1 (a gain factor)");
    std::vector<BoxDimension> box;
    for (const auto& p : s.parameters) {
        if (!std::isfinite(p.lower) || !std::isfinite(p.upper))
            throw InputError("--vary '" + p.name() + "': give a finite range, as " + p.name() +
                             ":lo..hi");
        box.push_back({p.reachableLower(), p.reachableUpper(), p.log});
    }

    // the controller, its gains, its loop
    if (s.controller.empty()) s.controller = s.parameters.front().component;
    const ComponentSpec* controller = study.find(s.controller);
    if (!controller)
        throw InputError("--controller: the study has no component '" + s.controller + "'");
    if (s.gains.empty())
        for (const char* g : {"kp", "kd"})
            if (registry.get(controller->typeName()).attributes->find(g))
                s.gains.push_back(s.controller + "." + g);
    std::vector<StudyParameter> gains;
    for (const auto& g : s.gains)
        gains.push_back(parseStudyParameter(g, registry, study, "--gains"));
    out.sampleRate = numberOf(registry, *controller, "sample_rate");
    const double delay = numberOf(registry, *controller, "delay");
    const bool sampled = s.delayCheck && out.sampleRate > 0 && std::isfinite(delay);
    double threshold = 0.1;
    for (std::size_t i = 0; i < study.size(); ++i)
        if (study.at(i).typeName() == "Study")
            threshold = numberOf(registry, study.at(i), "oscillation_threshold");

    RunBatchOptions batchOptions;
    batchOptions.jobs = s.jobs;
    batchOptions.columns = {"ring_force_z"};
    const RunBatch batch(study, registry, batchOptions);

    // the runs of a point: per scenario nominal, gains x factor, delay + samples
    auto gainValuesAt = [&](const std::vector<double>& x) {
        std::vector<double> values;
        for (const auto& g : gains) {
            double v = g.valueIn(registry, study);
            for (std::size_t i = 0; i < s.parameters.size(); ++i)
                if (s.parameters[i].name() == g.name()) v = x[i];
            values.push_back(v);
        }
        return values;
    };
    auto runsFor = [&](const std::vector<double>& x, const std::vector<Check>& checks,
                       std::vector<TuneRun>& runs) {
        runs = runChecks(batch, s, parameterSettings(s.parameters, x, registry, study), gains,
                         gainValuesAt(x), checks, delay, out.sampleRate, threshold);
    };
    std::vector<Check> checks{{"nominal"}};
    if (s.margin > 1) checks.push_back({"gains x" + exactText(s.margin), s.margin, 0});
    if (sampled) checks.push_back({"delay +1 sample", 1, 1});

    const BoxEvaluator evaluate = [&](const std::vector<std::vector<double>>& points) {
        std::vector<BoxEvaluation> results;
        for (const auto& x : points) {
            std::vector<TuneRun> runs;
            runsFor(x, checks, runs);
            TuneEvaluation e = summarizeRuns(s, runs);
            e.x = x;
            out.evaluations.push_back(e);
            results.push_back({s.maximize ? -e.objective : e.objective, e.violation});
        }
        return results;
    };
    const BoxSearchResult search = searchBox(box, evaluate, s.search);
    for (std::size_t k = 0; k < out.evaluations.size(); ++k)
        out.evaluations[k].stage = search.stages[k];
    out.gridCount = search.gridCount;
    out.best = search.best;
    out.refineStatus = search.refineStatus;

    // the margin the best point has
    if (out.best >= 0) {
        const std::vector<double>& x = out.evaluations[out.best].x;
        auto calm = [&](const Check& c) {
            std::vector<TuneRun> runs;
            runsFor(x, {c}, runs);
            for (const auto& r : runs)
                if (r.violation > 0) return false;
            return true;
        };
        out.gainMarginFound = s.margin;
        for (double f = s.margin * 1.25; f <= 8 + 1e-9; f *= 1.25) {
            if (!calm({"gains x" + exactText(f), f, 0})) break;
            out.gainMarginFound = f;
        }
        if (out.sampleRate > 0 && std::isfinite(delay)) {
            out.delaySamplesFound = 0;
            for (int k = 1; k <= 4; ++k) {
                if (!calm({"delay +" + std::to_string(k), 1, k})) break;
                out.delaySamplesFound = k;
            }
        }
        out.tuned = fixed;
        for (auto& p : parameterSettings(s.parameters, x, registry, study)) out.tuned.push_back(p);
    }
    // the compared cases, under the same scenarios and checks
    int otherRuns = 0;
    for (const SweepCase& c : s.compare) {
        const bool same =
            fs::absolute(c.study).lexically_normal() == fs::absolute(studyFile).lexically_normal();
        ModelSpec caseStudy = same ? study : readModelFile(c.study, registry);
        if (!same)
            for (const auto& f : fixed)
                if (caseStudy.find(f.component))
                    applySweepSetting(registry, caseStudy, f, "--set " + f.text());
        std::unique_ptr<RunBatch> own;
        if (!same) own = std::make_unique<RunBatch>(caseStudy, registry, batchOptions);
        const RunBatch& b = same ? batch : *own;
        ModelSpec edited = caseStudy;
        for (const auto& e : c.settings) applySweepSetting(registry, edited, e, c.id);
        std::vector<StudyParameter> caseGains;
        std::vector<double> values;
        for (const auto& g : gains)
            if (const ComponentSpec* gc = edited.find(g.component);
                gc && registry.get(gc->typeName()).attributes->find(g.attribute)) {
                caseGains.push_back(g);
                values.push_back(g.valueIn(registry, edited));
            }
        const auto runs = runChecks(b, s, c.settings, caseGains, values, checks, delay,
                                    out.sampleRate, threshold);
        TuneComparison comparison{c.id, summarizeRuns(s, runs), true};
        for (const auto& r : runs)
            if (r.check == "nominal" && r.violation > 0) comparison.calm = false;
        out.comparisons.push_back(comparison);
        otherRuns += own ? own->runsUsed() : 0;
    }
    out.runs = batch.runsUsed() + otherRuns;
    out.wallSeconds = std::chrono::duration<double>(Clock::now() - wallStart).count();
    return out;
}

}  // namespace handexo
