#include "handexo/core/BodyFrame.h"

namespace handexo {

using SimTK::MobilizedBody;
using SimTK::Rotation;
using SimTK::State;
using SimTK::Transform;
using SimTK::Vec3;

BodyFrame BodyFrame::mobilized(SimTK::MobilizedBodyIndex body) {
    BodyFrame f;
    f.m_carrier = body;
    return f;
}

BodyFrame BodyFrame::follower(SimTK::MobilizedBodyIndex carrier, const GearFollower& gear) {
    BodyFrame f;
    f.m_follower = true;
    f.m_carrier = carrier;
    f.m_gear = gear;
    return f;
}

double BodyFrame::calcFollowerAngle(const SimTK::SimbodyMatterSubsystem& matter,
                                    const State& state) const {
    return m_gear.ratio * matter.getMobilizedBody(m_gear.driver).getOneQ(state, m_gear.driverQ);
}

Transform BodyFrame::calcAxisFrame(const SimTK::SimbodyMatterSubsystem& matter,
                                   const State& state) const {
    return matter.getMobilizedBody(m_carrier).getBodyTransform(state) * m_gear.X_CA;
}

Transform BodyFrame::calcPose(const SimTK::SimbodyMatterSubsystem& matter,
                              const State& state) const {
    const Transform& X_GC = matter.getMobilizedBody(m_carrier).getBodyTransform(state);
    if (!m_follower) return X_GC;
    const Rotation R_AA(calcFollowerAngle(matter, state), SimTK::ZAxis);
    return X_GC * m_gear.X_CA * Transform(R_AA) * m_gear.X_AB;
}

Vec3 BodyFrame::calcAngularVelocity(const SimTK::SimbodyMatterSubsystem& matter,
                                    const State& state) const {
    const MobilizedBody& carrier = matter.getMobilizedBody(m_carrier);
    if (!m_follower) return carrier.getBodyAngularVelocity(state);
    const double rate =
        m_gear.ratio * matter.getMobilizedBody(m_gear.driver).getOneU(state, m_gear.driverQ);
    const Vec3 axis_G = carrier.getBodyRotation(state) * m_gear.X_CA.z();
    return carrier.getBodyAngularVelocity(state) + rate * axis_G;
}

Vec3 BodyFrame::calcStationVelocity(const SimTK::SimbodyMatterSubsystem& matter, const State& state,
                                    const Vec3& p_B) const {
    const MobilizedBody& carrier = matter.getMobilizedBody(m_carrier);
    if (!m_follower) return carrier.findStationVelocityInGround(state, p_B);
    // the carrier's point where the station is, plus the turn about the axis
    const Transform X_GB = calcPose(matter, state);
    const Vec3 p_G = X_GB * p_B;
    const Transform X_GA = calcAxisFrame(matter, state);
    const double rate =
        m_gear.ratio * matter.getMobilizedBody(m_gear.driver).getOneU(state, m_gear.driverQ);
    const Vec3 onCarrier =
        carrier.findStationVelocityInGround(state, carrier.findStationAtGroundPoint(state, p_G));
    return onCarrier + rate * X_GA.z() % (p_G - X_GA.p());
}

void BodyFrame::applyForceToStation(const SimTK::SimbodyMatterSubsystem& matter, const State& state,
                                    const Vec3& p_B, const Vec3& f_G,
                                    SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                                    SimTK::Vector& mobilityForces) const {
    const MobilizedBody& carrier = matter.getMobilizedBody(m_carrier);
    if (!m_follower) {
        carrier.applyForceToBodyPoint(state, p_B, f_G, bodyForces);
        return;
    }
    // virtual power f . v = f . v_C(p) + ratio u_driver (a x r) . f, with r from the axis to p
    const Vec3 p_G = calcPose(matter, state) * p_B;
    const Transform X_GA = calcAxisFrame(matter, state);
    carrier.applyForceToBodyPoint(state, carrier.findStationAtGroundPoint(state, p_G), f_G,
                                  bodyForces);
    const double moment = ~X_GA.z() * ((p_G - X_GA.p()) % f_G);
    matter.getMobilizedBody(m_gear.driver)
        .applyOneMobilityForce(state, m_gear.driverQ, m_gear.ratio * moment, mobilityForces);
}

double reflectedInertia(const GearFollower& gear) {
    // the axis in B: A's z through A's origin
    const Transform X_BA = ~gear.X_AB;
    const Vec3 axis_B = X_BA.z();
    const SimTK::Inertia aboutAxisPoint = gear.mass.calcShiftedInertia(X_BA.p());
    return gear.ratio * gear.ratio * (~axis_B * (aboutAxisPoint.toMat33() * axis_B));
}

bool isFixedToGround(const SimTK::SimbodyMatterSubsystem& matter, SimTK::MobilizedBodyIndex body) {
    for (const MobilizedBody* b = &matter.getMobilizedBody(body); !b->isGround();
         b = &b->getParentMobilizedBody()) {
        if (!MobilizedBody::Weld::isInstanceOf(*b)) return false;
    }
    return true;
}

}  // namespace handexo
