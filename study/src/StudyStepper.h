#pragma once
// The run's time stepper: Simbody's TimeStepper loop (the integrator advanced to a frame time,
// the system's scheduled and triggered events handled on the way), except that a scheduled event
// which changes nothing below Stage::Dynamics does not restart the integrator.
//
// Why: Simbody reinitializes the integrator after every event that changed any stage below
// Report. For CPodes that is CPodes::reInit: the BDF history goes back to first order, the
// initial step is estimated again and the Jacobian is recomputed (~NY realizations). A sampled
// controller's event (ControllerSampler) changes only the held command, a discrete variable of
// Stage::Dynamics: q, u and z stay continuous, only their derivatives jump. The history of the
// continuous states stays valid, and the integrator's own local error test sees the kink in u and
// shrinks the step or the order there, as it does at the study's own frame-time changes
// (the lagged muscle tension, StudyRunner::feedBack). At 155 Hz the restarts doubled the steps
// and multiplied the realizations by 2.5 (docs/performance.md). Events that move q, u or z, or
// that change the model's structure, still restart the integrator, exactly as Simbody does.
//
// The restart is postponed, not dropped: when the integrator fails to get past the event time
// without it, the stepper restarts it there and goes on. CPodes needs that at tight accuracy
// (1e-8 here): at order 1 it keeps h * f from before the jump instead of reloading it, so its
// error test fails down to a step of 1e-10 s.

#include <Simbody.h>

namespace handexo {

class StudyStepper {
public:
    StudyStepper(const SimTK::System& system, SimTK::Integrator& integrator);
    void initialize(const SimTK::State& initial);
    /// Advances towards `t`; returns at `t` (ReachedReportTime) or at any significant state
    /// before it (an event, the start of a continuous interval, the integrator's step limit), so
    /// the caller can watch every one.
    SimTK::Integrator::SuccessfulStepStatus stepTo(double t);
    /// Whether an event that changed stages from `lowestModified` up must restart the integrator.
    static bool restarts(SimTK::Stage lowestModified, SimTK::Event::Cause cause);

private:
    // the integrator's stepTo, restarting it where a postponed restart turns out to be needed
    SimTK::Integrator::SuccessfulStepStatus stepIntegrator(double t, double eventTime);
    // handles the events the integrator stopped for, then restarts it if they require it
    void handleEvents(SimTK::Event::Cause cause, const SimTK::Array_<SimTK::EventId>& ids);

    const SimTK::System& m_system;
    SimTK::Integrator& m_integrator;
    double m_lastEventTime = -SimTK::Infinity;
    // the restart an event asked for and the stepper postponed (Report: none), and its time
    SimTK::Stage m_postponed = SimTK::Stage::Report;
    double m_postponedAt = -SimTK::Infinity;
};

}  // namespace handexo
