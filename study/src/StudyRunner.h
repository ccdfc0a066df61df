#pragma once
// One run of a HybridStudy: the stages of a frame as short named functions, each timed, and what
// the analyses may look up (StudyContext). HybridStudy::run is the loop over them.

#include <Simbody.h>

#include <chrono>
#include <functional>
#include <memory>

#include "Recorder.h"
#include "RunWatchdog.h"
#include "StudyParts.h"
#include "StudyStepper.h"
#include "handexo/muscles/Muscle.h"
#include "handexo/study/HybridStudy.h"
#include "handexo/study/StateRecorder.h"

namespace handexo {

class StudyRunner : public StudyContext {
public:
    /// Start of the run: binds what the stages read, starts the analyses, fixes the columns and
    /// initializes the integrator at `initial`.
    StudyRunner(const StudyParts& parts, const SimTK::State& initial);
    ~StudyRunner() override;

    int frames() const { return m_frames; }
    // the stages, in the order a frame runs them; advance and watch return false when the
    // watchdog stopped the run (finish then reports why)
    bool advance(int frame);
    void inverseDynamics();
    void muscleState();
    void analyze();
    void record();
    bool watch();
    void feedBack();
    void reportProgress(const std::function<void(double)>& progress);
    /// End of the run: the analyses' summary keys, the watchdog's verdict (status, message,
    /// warnings), timing, parameters.
    StudyRun finish();

    // StudyContext
    const Model& model() const override { return *m_parts.model; }
    const StudySettingsSpec& settings() const override { return m_parts.study; }
    const Controller& controller() const override { return *m_parts.controller; }
    const std::vector<const Muscle*>& muscles() const override { return m_parts.muscles; }
    const std::vector<std::string>& prescribedCoordinates() const override {
        return m_parts.prescribed;
    }
    const std::string& motionCoordinate() const override { return m_parts.motionCoordinate; }
    const std::vector<FrameAnalysis*>& analyses() const override { return m_analysisView; }
    BoundOutput output(const std::string& path, const std::string& requester) const override;

private:
    using Clock = std::chrono::steady_clock;
    enum Stage { Advance, InverseDynamics, MuscleState, Analyses, Record, Watch, StageCount };
    void makeAnalyses();
    void startAnalyses(const SimTK::State& initial);
    void lap(Stage stage);
    const SimTK::State& state() const { return m_integrator->getState(); }

    const StudyParts& m_parts;
    const Clock::time_point m_started;
    Clock::time_point m_lap, m_lastProgress;
    double m_seconds[StageCount] = {};
    std::vector<double> m_analysisSeconds;
    int m_frames = 0, m_frame = 0;

    std::unique_ptr<SimTK::Integrator> m_integrator;
    std::unique_ptr<StudyStepper> m_stepper;
    RunWatchdog m_watchdog;
    BoundOutput m_ringDeflection, m_ringForce;  // what the watchdog bounds each frame
    std::vector<Muscle::Handle> m_muscles;
    std::vector<std::unique_ptr<FrameAnalysis>> m_analyses;
    std::vector<FrameAnalysis*> m_analysisView;
    std::vector<std::size_t> m_analysisOffsets;
    std::unique_ptr<Recorder> m_recorder;
    StateRecorder m_stateRecorder;  // the recorded frames' states (for the viewer)
    Table m_table, m_states;
    SimTK::State m_initial;

    // this frame
    SimTK::Vector m_motionForces;
    std::vector<MuscleFrame> m_muscleFrames;
    std::vector<double> m_analysisRow;
    FrameData m_data;
};

}  // namespace handexo
