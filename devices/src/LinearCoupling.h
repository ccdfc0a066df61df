#pragma once
// q_driven = ratio * q_driver between two single-q mobilizers, written directly as a Simbody
// Constraint::Custom (one holonomic equation) instead of CoordinateCoupler's general Function.

#include <Simbody.h>

namespace handexo {

class LinearCoupling : public SimTK::Constraint::Custom::Implementation {
public:
    LinearCoupling(SimTK::SimbodyMatterSubsystem& matter, const SimTK::MobilizedBody& driver,
                   int driverQ, const SimTK::MobilizedBody& driven, int drivenQ, double ratio);
    Implementation* clone() const override { return new LinearCoupling(*this); }

    void calcPositionErrors(const SimTK::State& state,
                            const SimTK::Array_<SimTK::Transform, SimTK::ConstrainedBodyIndex>&,
                            const SimTK::Array_<SimTK::Real, SimTK::ConstrainedQIndex>& q,
                            SimTK::Array_<SimTK::Real>& perr) const override;
    void calcPositionDotErrors(const SimTK::State& state,
                               const SimTK::Array_<SimTK::SpatialVec, SimTK::ConstrainedBodyIndex>&,
                               const SimTK::Array_<SimTK::Real, SimTK::ConstrainedQIndex>& qDot,
                               SimTK::Array_<SimTK::Real>& pverr) const override;
    void calcPositionDotDotErrors(
        const SimTK::State& state,
        const SimTK::Array_<SimTK::SpatialVec, SimTK::ConstrainedBodyIndex>&,
        const SimTK::Array_<SimTK::Real, SimTK::ConstrainedQIndex>& qDotDot,
        SimTK::Array_<SimTK::Real>& paerr) const override;
    void addInPositionConstraintForces(
        const SimTK::State& state, const SimTK::Array_<SimTK::Real>& multipliers,
        SimTK::Array_<SimTK::SpatialVec, SimTK::ConstrainedBodyIndex>&,
        SimTK::Array_<SimTK::Real, SimTK::ConstrainedQIndex>& qForces) const override;

private:
    SimTK::ConstrainedMobilizerIndex m_driver, m_driven;
    SimTK::MobilizerQIndex m_driverQ, m_drivenQ;
    double m_ratio;
};

}  // namespace handexo
