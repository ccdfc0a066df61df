#include "handexo/studies/Calibration.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <limits>
#include <optional>

#include "handexo/base/Diagnostics.h"
#include "handexo/base/Registry.h"
#include "handexo/studies/RunBatch.h"
#include "handexo/studies/StudySettings.h"

namespace handexo {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string attributeText(const Registry& registry, const ComponentSpec& spec,
                          const std::string& name) {
    return registry.get(spec.typeName()).attributes->find(name)->format(spec);
}

double attributeNumber(const Registry& registry, const ComponentSpec& spec,
                       const std::string& name) {
    return registry.get(spec.typeName()).attributes->find(name)->numbers(spec).at(0);
}

// the raised-cosine motion the session's cycles drive
const ComponentSpec& findMotion(const ModelSpec& study, const std::string& name,
                                const Registry& registry, const std::string& file) {
    for (std::size_t i = 0; i < study.size(); ++i) {
        const ComponentSpec& c = study.at(i);
        if (c.typeName() != "PrescribedCoordinate" || (!name.empty() && c.name != name)) continue;
        if (attributeText(registry, c, "shape") != "raised_cosine")
            throw InputError(c.where, c.typeName(), c.name,
                             "the calibrated motion must have shape=\"raised_cosine\" (its period "
                             "follows the session's cycles)");
        return c;
    }
    throw InputError(SourceLocation{file, 0}, "", "",
                     name.empty() ? "has no PrescribedCoordinate with shape=\"raised_cosine\" to "
                                    "drive with the session's cycles"
                                  : "has no PrescribedCoordinate '" + name + "' (--motion)");
}

// the residuals of one run's curves against the session's
struct Weights {
    std::vector<int> session, simulated;  // signal indices
    std::vector<std::vector<double>> sd;  // per signal and point, floored
};

std::vector<double> residuals(const signal::SessionCurves& sim, const signal::SessionCurves& s,
                              const Weights& w) {
    std::vector<double> r;
    for (std::size_t k = 0; k < w.session.size(); ++k) {
        const auto& a = sim.mean[w.simulated[k]];
        const auto& b = s.mean[w.session[k]];
        for (std::size_t j = 0; j < b.size(); ++j) r.push_back((a[j] - b[j]) / w.sd[k][j]);
    }
    return r;
}

}  // namespace

std::string overlayXml(const std::vector<SweepSetting>& settings, const std::string& comment) {
    std::string xml =
        "<?xml version=\"1.0\"?>\n<!-- " + comment + " -->\n<handexo version=\"1\">\n";
    for (const auto& s : settings)
        xml += "  <set parameter=\"" + s.parameter() + "\" value=\"" + s.value + "\"/>\n";
    return xml + "</handexo>\n";
}

CalibrationResult calibrate(const ModelSpec& study, const std::string& studyFile,
                            const signal::SessionCurves& session,
                            const CalibrationSettings& settings, const Registry& registry) {
    using Clock = std::chrono::steady_clock;
    const auto wallStart = Clock::now();
    CalibrationResult out;
    out.studyFile = studyFile;
    out.session = session;

    // the motion at the session's cycle duration, repeated
    const ComponentSpec& motion = findMotion(study, settings.motion, registry, studyFile);
    const ComponentSpec& studyElement = findStudyElement(study, studyFile);
    if (!(session.cycleDuration > 0))
        throw InputError(SourceLocation{session.source, 0}, "", "", "has no mean cycle duration");
    if (settings.cycles < 3)
        throw InputError(
            "calibration: --cycles must be at least 3 (the first and last "
            "simulated cycles are cut off)");
    const double start = attributeNumber(registry, motion, "start_time");
    const std::string period = exactText(session.cycleDuration);
    out.motion = {{motion.name, "period", period},
                  {motion.name, "cycles", std::to_string(settings.cycles)},
                  {studyElement.name, "duration",
                   exactText(start + settings.cycles * session.cycleDuration)}};
    if (settings.accuracy > 0)
        out.motion.push_back({studyElement.name, "accuracy", exactText(settings.accuracy)});

    std::vector<StudyParameter> parameters = settings.parameters;
    if (settings.fitRange) {
        bool named = false;
        for (const auto& p : parameters)
            named = named || (p.component == motion.name &&
                              (p.attribute == "amplitude" || p.attribute == "amplitude_deg"));
        if (!named) {
            StudyParameter range =
                parseStudyParameter(motion.name + ".amplitude_deg", registry, study, "--fit");
            if (!std::isfinite(range.lower)) range.lower = 1;
            if (!std::isfinite(range.upper)) range.upper = 90;
            parameters.push_back(range);
        }
    }
    out.parameters = parameters;
    for (const auto& p : parameters) {
        const double v = p.valueIn(registry, study);
        if (!(v >= p.reachableLower() && v <= p.reachableUpper()))
            throw InputError("--fit '" + p.name() + "': the study's value " + exactText(v) +
                             " lies outside the range " + exactText(p.lower) + ".." +
                             exactText(p.upper));
        out.start.push_back(v);
    }

    // the signals and their weights
    const std::vector<std::string> simulatedNames{"motor_angle", "motor_speed", "force_x",
                                                  "force_y", "force_z"};
    std::vector<std::string> names = settings.signals;
    if (names.empty())
        for (const auto& n : simulatedNames)
            if (session.find(n) >= 0) names.push_back(n);
    Weights w;
    for (const auto& n : names) {
        const auto it = std::find(simulatedNames.begin(), simulatedNames.end(), n);
        if (it == simulatedNames.end())
            throw InputError("--signals '" + n +
                             "': a simulation has motor_angle, motor_speed, force_x, force_y, "
                             "force_z");
        const int k = session.find(n);
        if (k < 0)
            throw InputError(SourceLocation{session.source, 0}, "", "",
                             "has no signal '" + n + "'");
        double meanSd = 0;
        for (double v : session.std[k]) meanSd += v / session.std[k].size();
        if (!(meanSd > 0))
            throw InputError(SourceLocation{session.source, 0}, "", "",
                             "signal '" + n + "' has no spread over its " +
                                 std::to_string(session.cycles) +
                                 " cycle(s): calibration weights each point by the session's "
                                 "standard deviation and needs at least two cycles");
        std::vector<double> sd = session.std[k];
        for (auto& v : sd) v = std::max(v, settings.sdFloor * meanSd);
        w.session.push_back(k);
        w.simulated.push_back(int(it - simulatedNames.begin()));
        w.sd.push_back(sd);
    }

    // the runs: each point a case of the batch, processed like the session
    RunBatchOptions batchOptions;
    batchOptions.jobs = settings.jobs;
    batchOptions.columns = {"motor_angle", "ring_force_x", "ring_force_y", "ring_force_z"};
    const RunBatch batch(study, registry, batchOptions);
    auto curvesAt = [&](const std::vector<std::vector<double>>& points) {
        std::vector<std::vector<SweepSetting>> cases;
        for (const auto& x : points) {
            std::vector<SweepSetting> c = out.motion;
            for (auto& s : parameterSettings(parameters, x, registry, study)) c.push_back(s);
            cases.push_back(c);
        }
        std::vector<std::optional<signal::SessionCurves>> curves(points.size());
        const auto outcomes = batch.run(cases);
        for (std::size_t i = 0; i < outcomes.size(); ++i) {
            if (!outcomes[i].ok) continue;
            try {
                curves[i] = signal::simulatedCurves(outcomes[i].run.table, "simulation", session);
            } catch (const InputError&) {
                // no full cycle in this run: a failed point
            }
        }
        return curves;
    };

    LeastSquaresProblem problem;
    for (std::size_t i = 0; i < parameters.size(); ++i) {
        problem.start.push_back(out.start[i]);
        problem.lower.push_back(parameters[i].reachableLower());
        problem.upper.push_back(parameters[i].reachableUpper());
        const double width = parameters[i].upper - parameters[i].lower;
        problem.scale.push_back(out.start[i] != 0 ? std::abs(out.start[i])
                                                  : (std::isfinite(width) ? 0.1 * width : 1.0));
    }
    problem.residuals = [&](const std::vector<std::vector<double>>& points) {
        std::vector<std::vector<double>> r(points.size());
        const auto curves = curvesAt(points);
        for (std::size_t i = 0; i < points.size(); ++i)
            if (curves[i]) r[i] = residuals(*curves[i], session, w);
        return r;
    };
    // every input checked: the solver makes its log's folder
    out.fit = solveLeastSquares(problem, settings.solver);
    out.values = out.fit.x;

    // the curves at the start and at the fit, for the report
    const auto ends = curvesAt({out.start, out.values});
    if (!ends[0] || !ends[1]) throw std::runtime_error("calibration: a final run failed");
    out.atStart = *ends[0];
    out.atFit = *ends[1];
    for (std::size_t k = 0; k < names.size(); ++k) {
        const auto& a = out.atFit.mean[w.simulated[k]];
        const auto& b = session.mean[w.session[k]];
        double ss = 0, mean = 0, total = 0;
        for (double v : b) mean += v / b.size();
        for (std::size_t j = 0; j < b.size(); ++j) {
            ss += (a[j] - b[j]) * (a[j] - b[j]);
            total += (b[j] - mean) * (b[j] - mean);
        }
        out.signals.push_back(
            {names[k], std::sqrt(ss / b.size()), total > 0 ? 1 - ss / total : kNaN});
    }
    // the motion's period and the study's duration, not the calibration's repetitions
    const double cycles = attributeNumber(registry, motion, "cycles");
    const double duration = attributeNumber(registry, studyElement, "duration");
    const double oldPeriod = attributeNumber(registry, motion, "period");
    std::vector<SweepSetting> motionOverlay{{motion.name, "period", period}};
    if (cycles > 0 && std::abs(duration - (start + cycles * oldPeriod)) < 1e-9)
        motionOverlay.push_back(
            {studyElement.name, "duration", exactText(start + cycles * session.cycleDuration)});
    out.overlay = parameterSettings(parameters, out.values, registry, study);
    out.overlay.insert(out.overlay.end(), motionOverlay.begin(), motionOverlay.end());
    for (std::size_t i = 0; i < parameters.size(); ++i) {
        const double se = out.fit.statistics.standardErrors[i];
        if (!std::isfinite(se)) continue;
        for (int sign : {-1, 1}) {
            std::vector<double> x = out.values;
            x[i] = std::clamp(x[i] + 2 * sign * se, parameters[i].reachableLower(),
                              parameters[i].reachableUpper());
            std::vector<SweepSetting> overlay = parameterSettings(parameters, x, registry, study);
            overlay.insert(overlay.end(), motionOverlay.begin(), motionOverlay.end());
            out.scenarios.emplace_back(parameters[i].name() + (sign < 0 ? "-2se" : "+2se"),
                                       overlay);
        }
    }
    out.runs = batch.runsUsed();
    out.wallSeconds = std::chrono::duration<double>(Clock::now() - wallStart).count();
    return out;
}

}  // namespace handexo
