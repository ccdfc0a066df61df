#include "StudyRunner.h"

#include <cmath>

#include "RunParameters.h"
#include "RunSummary.h"
#include "StudyIntegrator.h"
#include "StudyWatch.h"
#include "handexo/controllers/Controller.h"
#include "handexo/core/Model.h"
#include "handexo/core/ModelOutputs.h"
#include "handexo/study/SummaryKeys.h"

namespace handexo {

namespace {
// The time of frame k, as the double nearest k * interval: k / (1 / interval) when the frame
// rate is a whole number of hertz (1 ms: k / 1000), so that frame times and a sampled
// controller's sample times k / rate coincide exactly where they meet (k * 0.001 can be an ulp
// off).
double frameTime(int frame, double interval) {
    const double rate = 1.0 / interval;
    if (std::abs(rate - std::round(rate)) < 1e-9 * rate) return frame / std::round(rate);
    return frame * interval;
}
}  // namespace

StudyRunner::StudyRunner(const StudyParts& parts, const SimTK::State& initial)
    : m_parts(parts),
      m_started(Clock::now()),
      m_lap(m_started),
      m_lastProgress(m_started),
      m_watchdog(watchdogLimits(parts.study)),
      m_stateRecorder(*parts.model) {
    const Model& model = *parts.model;
    const StudySettingsSpec& s = parts.study;
    m_frames = int(StudySettings::frameCount(s));  // at most max_frames
    for (const Muscle* m : parts.muscles) m_muscles.push_back(m->bind(model));
    m_muscleFrames.resize(m_muscles.size());
    m_initial = initial;
    model.system().realize(m_initial, SimTK::Stage::Velocity);  // (a copy's cache is stale)
    makeAnalyses();
    startAnalyses(m_initial);
    m_table = Table(m_recorder->columns());
    m_table.reserve(m_recorder->rowsFor(m_frames));
    m_states = m_stateRecorder.makeTable();
    m_states.reserve(m_recorder->rowsFor(m_frames));
    m_integrator = makeStudyIntegrator(model.system(), s);
    // the stepper handles the events (a sampled controller's loop) between frames, without
    // restarting the integrator at a sample (StudyStepper.h); control comes back to the watchdog
    // at every event and internal step limit
    m_stepper = std::make_unique<StudyStepper>(model.system(), *m_integrator);
    const std::string& cell = parts.controller->fields().load_cell;
    m_ringDeflection = output(cell + ".deflection", "the run's watchdog");
    m_ringForce = output(cell + ".force", "the run's watchdog");
    SimTK::State start = initial;
    model.system().prescribe(start);
    m_stepper->initialize(start);
    m_lap = Clock::now();
}

StudyRunner::~StudyRunner() = default;

void StudyRunner::makeAnalyses() {
    for (const auto& [element, settings] : m_parts.elements)
        for (auto& a : element->makeAnalyses(*settings)) m_analyses.push_back(std::move(a));
    for (const auto& make : m_parts.added) m_analyses.push_back(make());
    m_analyses.push_back(std::make_unique<RunSummary>());
    for (const auto& a : m_analyses) m_analysisView.push_back(a.get());
    m_analysisSeconds.assign(m_analyses.size(), 0.0);
}

void StudyRunner::startAnalyses(const SimTK::State& initial) {
    std::vector<Recorder::AnalysisColumns> columns;
    std::size_t offset = 0;
    for (const auto& a : m_analyses) {
        a->start(*this, initial);
        columns.push_back({a->name(), a->columns(), offset});
        m_analysisOffsets.push_back(offset);
        offset += columns.back().columns.size();
    }
    m_analysisRow.assign(offset, 0.0);
    const ControllerFields& f = m_parts.controller->fields();
    const Recorder::Defaults defaults{m_parts.motionCoordinate, f.motor, m_parts.controller->name(),
                                      f.load_cell};
    m_recorder =
        std::make_unique<Recorder>(*m_parts.model, m_parts.report ? &*m_parts.report : nullptr,
                                   defaults, columns, m_parts.study.report_interval);
}

BoundOutput StudyRunner::output(const std::string& path, const std::string& requester) const {
    return bindOutput(*m_parts.model, path, SourceLocation{m_parts.model->spec().sourceFile, 0},
                      "analysis", requester);
}

void StudyRunner::lap(Stage stage) {
    const Clock::time_point now = Clock::now();
    m_seconds[stage] += std::chrono::duration<double>(now - m_lap).count();
    m_lap = now;
}

bool StudyRunner::advance(int frame) {
    m_frame = frame;
    const double t = frameTime(frame, m_parts.study.report_interval);
    if (frame > 0 && !advanceWatched(*m_stepper, *m_integrator, t, m_watchdog)) {
        lap(Advance);
        return false;
    }
    const SimTK::State& s = state();
    if (std::abs(s.getTime() - t) > 1e-9 * std::max(1.0, t))
        throw std::runtime_error("the integrator stopped at t = " + std::to_string(s.getTime()) +
                                 " s instead of the frame at " + std::to_string(t) + " s");
    lap(Advance);
    return true;
}

void StudyRunner::inverseDynamics() {
    const SimTK::State& s = state();
    m_parts.model->system().realize(s, SimTK::Stage::Acceleration);
    m_parts.model->matter().findMotionForces(s, m_motionForces);
    lap(InverseDynamics);
}

void StudyRunner::muscleState() {
    const SimTK::State& s = state();
    for (std::size_t i = 0; i < m_muscles.size(); ++i) {
        const Muscle& muscle = m_muscles[i].muscle();
        MuscleFrame& m = m_muscleFrames[i];
        m_muscles[i].path().calcGeometry(s, m.geometry, true);
        const double length = m.geometry.length, speed = m.geometry.lengtheningSpeed;
        // the force-velocity extrapolation can dip below zero at extreme shortening speeds
        m.maxActiveForce = std::max(0.0, muscle.calcMaxActiveForce(length, speed));
        m.passiveForce = muscle.calcPassiveForce(length, speed);
        m.appliedTension = m_muscles[i].tension().get(s);
    }
    m_data.index = m_frame;
    m_data.time = s.getTime();
    m_data.last = m_frame + 1 == m_frames;
    m_data.state = &s;
    m_data.motionForces = &m_motionForces;
    m_data.muscles = &m_muscleFrames;
    lap(MuscleState);
}

void StudyRunner::analyze() {
    for (std::size_t k = 0; k < m_analyses.size(); ++k) {
        const Clock::time_point start = Clock::now();
        m_analyses[k]->analyze(m_data, m_analysisRow.data() + m_analysisOffsets[k]);
        m_analysisSeconds[k] += std::chrono::duration<double>(Clock::now() - start).count();
    }
    lap(Analyses);
}

void StudyRunner::record() {
    if (m_recorder->records(m_frame)) {
        m_recorder->record(state(), m_analysisRow, m_table);
        m_stateRecorder.record(state(), m_states);
    }
    lap(Record);
}

bool StudyRunner::watch() {
    Vec3 deflection, force;
    m_ringDeflection.calc(state(), deflection.data());
    m_ringForce.calc(state(), force.data());
    const bool goOn = watchFrame(m_watchdog, m_parts.model->built(), state(), deflection, force);
    lap(Watch);
    return goOn;
}

void StudyRunner::feedBack() {
    // (the frame's state is the integrator's own, as interpolation is off)
    for (std::size_t k = 0; k < m_analyses.size(); ++k) {
        const Clock::time_point start = Clock::now();
        m_analyses[k]->feedBack(m_data, m_integrator->updAdvancedState());
        m_analysisSeconds[k] += std::chrono::duration<double>(Clock::now() - start).count();
    }
    lap(Analyses);
}

void StudyRunner::reportProgress(const std::function<void(double)>& progress) {
    if (!progress) return;
    const Clock::time_point now = Clock::now();
    if (now - m_lastProgress > std::chrono::milliseconds(50) || m_frame + 1 == m_frames) {
        progress(double(m_frame + 1) / m_frames);
        m_lastProgress = now;
    }
}

StudyRun StudyRunner::finish() {
    StudyRun run;
    for (const auto& a : m_analyses) a->finish(run.summary);
    addVerdict(m_watchdog, m_table, run.summary);
    run.table = std::move(m_table);
    run.states = std::move(m_states);
    run.summary[summary_keys::kWallTime] =
        std::chrono::duration<double>(Clock::now() - m_started).count();
    nlohmann::json& timing = run.summary[summary_keys::kTiming];
    timing = {{"advance_s", m_seconds[Advance]},
              {"inverse_dynamics_s", m_seconds[InverseDynamics]},
              {"muscle_state_s", m_seconds[MuscleState]},
              {"analyses_s", m_seconds[Analyses]},
              {"record_s", m_seconds[Record]},
              {"watch_s", m_seconds[Watch]},
              {"integrator_steps", m_integrator->getNumStepsTaken()},
              {"realizations", m_integrator->getNumRealizations()}};
    for (std::size_t k = 0; k < m_analyses.size(); ++k)
        timing["analyses"][m_analyses[k]->name() + "_s"] = m_analysisSeconds[k];
    run.summary[summary_keys::kParameters] = describeRunParameters(m_parts, m_initial);
    return run;
}

}  // namespace handexo
