#include "LinearCoupling.h"

namespace handexo {

using SimTK::Array_;
using SimTK::ConstrainedQIndex;
using SimTK::Real;

LinearCoupling::LinearCoupling(SimTK::SimbodyMatterSubsystem& matter,
                               const SimTK::MobilizedBody& driver, int driverQ,
                               const SimTK::MobilizedBody& driven, int drivenQ, double ratio)
    : Implementation(matter, 1, 0, 0), m_driverQ(driverQ), m_drivenQ(drivenQ), m_ratio(ratio) {
    m_driver = addConstrainedMobilizer(driver);
    m_driven = addConstrainedMobilizer(driven);
}

// perr = q_driven - ratio q_driver, and its first and second time derivatives
void LinearCoupling::calcPositionErrors(
    const SimTK::State& s, const Array_<SimTK::Transform, SimTK::ConstrainedBodyIndex>&,
    const Array_<Real, ConstrainedQIndex>& q, Array_<Real>& perr) const {
    perr[0] = getOneQ(s, q, m_driven, m_drivenQ) - m_ratio * getOneQ(s, q, m_driver, m_driverQ);
}

void LinearCoupling::calcPositionDotErrors(
    const SimTK::State& s, const Array_<SimTK::SpatialVec, SimTK::ConstrainedBodyIndex>&,
    const Array_<Real, ConstrainedQIndex>& qDot, Array_<Real>& pverr) const {
    pverr[0] = getOneQDot(s, qDot, m_driven, m_drivenQ) -
               m_ratio * getOneQDot(s, qDot, m_driver, m_driverQ);
}

void LinearCoupling::calcPositionDotDotErrors(
    const SimTK::State& s, const Array_<SimTK::SpatialVec, SimTK::ConstrainedBodyIndex>&,
    const Array_<Real, ConstrainedQIndex>& qDotDot, Array_<Real>& paerr) const {
    paerr[0] = getOneQDotDot(s, qDotDot, m_driven, m_drivenQ) -
               m_ratio * getOneQDotDot(s, qDotDot, m_driver, m_driverQ);
}

// the multiplier acts on each coordinate with its coefficient in perr
void LinearCoupling::addInPositionConstraintForces(
    const SimTK::State& s, const Array_<Real>& multipliers,
    Array_<SimTK::SpatialVec, SimTK::ConstrainedBodyIndex>&,
    Array_<Real, ConstrainedQIndex>& qForces) const {
    addInOneQForce(s, m_driven, m_drivenQ, multipliers[0], qForces);
    addInOneQForce(s, m_driver, m_driverQ, -m_ratio * multipliers[0], qForces);
}

}  // namespace handexo
