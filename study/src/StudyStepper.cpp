#include "StudyStepper.h"

#include <algorithm>

namespace handexo {

using SimTK::Event;
using SimTK::Integrator;
using SimTK::Stage;

StudyStepper::StudyStepper(const SimTK::System& system, SimTK::Integrator& integrator)
    : m_system(system), m_integrator(integrator) {}

void StudyStepper::initialize(const SimTK::State& initial) {
    m_integrator.initialize(initial);
    m_lastEventTime = -SimTK::Infinity;
}

bool StudyStepper::restarts(Stage lowestModified, Event::Cause cause) {
    // (a triggered event's witnesses are recomputed only at the start of a continuous interval)
    if (cause != Event::Cause::Scheduled) return lowestModified < Stage::Report;
    return lowestModified < Stage::Dynamics;
}

void StudyStepper::handleEvents(Event::Cause cause, const SimTK::Array_<SimTK::EventId>& ids) {
    SimTK::HandleEventsOptions options(m_integrator.getConstraintToleranceInUse());
    if (m_integrator.isInfinityNormInUse())
        options.setOption(SimTK::HandleEventsOptions::UseInfinityNorm);
    SimTK::HandleEventsResults results;
    m_system.handleEvents(m_integrator.updAdvancedState(), cause, ids, options, results);
    const bool terminate =
        results.getExitStatus() == SimTK::HandleEventsResults::ShouldTerminate;
    const Stage lowest = results.getLowestModifiedStage();
    const bool restart = restarts(lowest, cause);
    if (terminate || restart) m_integrator.reinitialize(restart ? lowest : Stage::Report, terminate);
    if (!restart && lowest < Stage::Report) {
        m_postponed = std::min(m_postponed, lowest);
        m_postponedAt = m_integrator.getTime();
    }
}

Integrator::SuccessfulStepStatus StudyStepper::stepIntegrator(double t, double eventTime) {
    try {
        const Integrator::SuccessfulStepStatus status = m_integrator.stepTo(t, eventTime);
        if (m_integrator.getTime() > m_postponedAt) m_postponed = Stage::Report;
        return status;
    } catch (const std::exception&) {
        // failed right after an event whose restart was postponed: restart there and go on
        if (m_postponed == Stage::Report || m_integrator.getTime() != m_postponedAt) throw;
        m_integrator.reinitialize(m_postponed, false);
        m_postponed = Stage::Report;
        return m_integrator.stepTo(t, eventTime);  // (the start of a continuous interval)
    }
}

Integrator::SuccessfulStepStatus StudyStepper::stepTo(double t) {
    if (m_integrator.isSimulationOver()) return Integrator::EndOfSimulation;
    // the next scheduled event; one already handled at this time is not due again
    const double now = m_integrator.getTime();
    m_system.realize(m_integrator.getState(), Stage::Time);
    m_system.realize(m_integrator.getAdvancedState(), Stage::Time);
    double nextEvent = SimTK::Infinity;
    SimTK::Array_<SimTK::EventId> eventIds;
    m_system.calcTimeOfNextScheduledEvent(m_integrator.getState(), nextEvent, eventIds,
                                          m_lastEventTime != now);
    const Integrator::SuccessfulStepStatus status = stepIntegrator(t, std::min(nextEvent, t));
    switch (status) {
        case Integrator::ReachedScheduledEvent:
            handleEvents(Event::Cause::Scheduled, eventIds);
            m_lastEventTime = m_integrator.getTime();
            break;
        case Integrator::TimeHasAdvanced:
            handleEvents(Event::Cause::TimeAdvanced, {});
            break;
        case Integrator::ReachedEventTrigger:
            handleEvents(Event::Cause::Triggered, m_integrator.getTriggeredEvents());
            break;
        case Integrator::EndOfSimulation:
            handleEvents(Event::Cause::Termination, {});
            break;
        default:  // ReachedReportTime, ReachedStepLimit, StartOfContinuousInterval
            break;
    }
    return status;
}

}  // namespace handexo
