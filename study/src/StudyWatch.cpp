#include "StudyWatch.h"

#include <cmath>
#include <cstdio>

#include "handexo/base/FiniteCheck.h"
#include "handexo/core/SystemBuilder.h"
#include "handexo/study/RunColumns.h"
#include "handexo/study/SummaryKeys.h"

namespace handexo {

WatchdogLimits watchdogLimits(const StudySettingsSpec& settings) {
    WatchdogLimits limits;
    limits.maxSteps = settings.max_steps;
    limits.maxWallTime = settings.max_wall_time;
    return limits;
}

namespace {
// Simbody's exception text, on one line
std::string oneLine(std::string text) {
    for (char& c : text)
        if (c == '\n' || c == '\r') c = ' ';
    std::string out;
    for (char c : text)
        if (!(c == ' ' && !out.empty() && out.back() == ' ')) out += c;
    return out;
}

double norm(const Vec3& v) {
    return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
}
}  // namespace

bool advanceWatched(StudyStepper& stepper, const SimTK::Integrator& integrator, double t,
                    RunWatchdog& watchdog) {
    for (;;) {
        SimTK::Integrator::SuccessfulStepStatus status;
        try {
            status = stepper.stepTo(t);
        } catch (const std::exception& e) {
            watchdog.stopUnstable(integrator.getTime(),
                                  "the integrator failed: " + oneLine(e.what()));
            return false;
        }
        const SimTK::State& s = integrator.getState();
        if (!watchdog.checkStep(s.getTime(), &s.getY()[0], s.getNY(),
                                integrator.getNumStepsTaken()) ||
            !watchdog.checkSpeeds(s.getTime(), &s.getU()[0], s.getNU()))
            return false;
        if (s.getTime() >= t || (status == SimTK::Integrator::ReachedReportTime &&
                                 t - s.getTime() <= 1e-9 * std::max(1.0, t)))
            return true;
        if (integrator.isSimulationOver()) {
            watchdog.stopUnstable(s.getTime(), "the integrator ended the run: " +
                                                   integrator.getTerminationReasonString(
                                                       integrator.getTerminationReason()));
            return false;
        }
    }
}

bool watchFrame(RunWatchdog& watchdog, const SystemBuilder& built, const SimTK::State& s,
                const Vec3& deflection, const Vec3& force) {
    const double t = s.getTime();
    for (const CoordinateInfo& c : built.coordinates())
        watchdog.checkRange(t, c.name, built.getCoordinateValue(s, c.name), c.rangeMin, c.rangeMax);
    return watchdog.checkFrame(t, norm(deflection), norm(force));
}

namespace {
bool startsWith(const std::string& s, const std::string& prefix) {
    return s.rfind(prefix, 0) == 0;
}
}  // namespace

void addVerdict(const RunWatchdog& watchdog, const Table& table, nlohmann::json& summary) {
    std::vector<std::string> warnings = watchdog.warnings();
    // every number that is not finite, explained: a frame whose load sharing failed has no
    // activations, forces or residuals (NaN); anything else is named where it starts
    const int timeColumn = table.find(run_columns::kTime);
    const int sharingFailures = summary.value(summary_keys::kLoadSharingFailures, 0);
    for (const NonFinite& f : findNonFinite(table)) {
        const bool sharing = startsWith(f.column, run_columns::kActivationPrefix) ||
                             startsWith(f.column, run_columns::force("")) ||
                             startsWith(f.column, run_columns::residual(""));
        if (sharing && sharingFailures > 0) continue;
        char text[256];
        std::snprintf(text, sizeof text,
                      "column '%s' holds %zu values that are not finite, from "
                      "t = %.6g s",
                      f.column.c_str(), f.count,
                      timeColumn >= 0 ? table.at(f.row, timeColumn) : NAN);
        warnings.push_back(text);
    }
    if (sharingFailures > 0)
        warnings.push_back("load sharing failed on " + std::to_string(sharingFailures) +
                           " frames: their activation_, force_ and residual_ values are NaN "
                           "(load_sharing_status says which)");
    for (const auto& key : findNonFinite(summary))
        warnings.push_back("summary key '" + key + "' is not finite (null in summary.json)");
    summary[summary_keys::kStatus] = toString(watchdog.status());
    summary[summary_keys::kMessage] = watchdog.message();
    summary[summary_keys::kWarnings] = warnings;
}

}  // namespace handexo
