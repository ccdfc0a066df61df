#pragma once
// A study's integrator and frames under a RunWatchdog: what HybridStudy's loop calls.

#include <Simbody.h>

#include <nlohmann/json.hpp>

#include "RunWatchdog.h"
#include "StudyStepper.h"
#include "handexo/base/Attribute.h"
#include "handexo/base/Table.h"
#include "handexo/study/StudySettings.h"

namespace handexo {

class SystemBuilder;

/// The watchdog's limits for a run of `settings` (its max_steps and max_wall_time).
WatchdogLimits watchdogLimits(const StudySettingsSpec& settings);

/// Advances `stepper` to time t, showing the watchdog every return of the integrator (the
/// stepper returns at every significant state; the integrator must have an internal step limit:
/// makeStudyIntegrator sets the watchdog's collapse window), so that control comes back at least
/// that often. An exception of the integrator (Simbody's StepFailed)
/// stops the run as unstable. False when the run stopped; the integrator is then at the stop.
bool advanceWatched(StudyStepper& stepper, const SimTK::Integrator& integrator, double t,
                    RunWatchdog& watchdog);

/// A frame's checks at state s (realized to Acceleration): the ring deflection and force (any
/// frame), and every coordinate against its declared range (warnings). False when it stopped.
bool watchFrame(RunWatchdog& watchdog, const SystemBuilder& built, const SimTK::State& s,
                const Vec3& deflection, const Vec3& force);

/// Adds the verdict to a run's summary: `status` (ok | unstable | timeout), `message` (the stop's
/// time and cause, "" when ok) and `warnings` (a list, empty when none): the watchdog's, and one
/// for every column of `table` and key of `summary` that holds a number that is not finite
/// (frames whose load sharing failed explain their NaN activations, forces and residuals).
void addVerdict(const RunWatchdog& watchdog, const Table& table, nlohmann::json& summary);

}  // namespace handexo
