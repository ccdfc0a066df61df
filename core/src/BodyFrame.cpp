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

Transform BodyFrame::followerPose(const Transform& X_GC, double angle) const {
    return X_GC * m_gear.X_CA * Transform(Rotation(angle, SimTK::ZAxis)) * m_gear.X_AB;
}

Transform BodyFrame::calcPose(const SimTK::SimbodyMatterSubsystem& matter,
                              const State& state) const {
    const Transform& X_GC = matter.getMobilizedBody(m_carrier).getBodyTransform(state);
    if (!m_follower) return X_GC;
    return followerPose(X_GC, calcFollowerAngle(matter, state));
}

BodyPlacement BodyFrame::calcPlacement(const SimTK::SimbodyMatterSubsystem& matter,
                                       const State& state) const {
    const MobilizedBody& carrier = matter.getMobilizedBody(m_carrier);
    const Transform& X_GC = carrier.getBodyTransform(state);
    BodyPlacement at;
    at.carrierOrigin = X_GC.p();
    at.carrierVelocity = carrier.getBodyVelocity(state);
    if (!m_follower) {
        at.X_GB = X_GC;
        return at;
    }
    const MobilizedBody& driver = matter.getMobilizedBody(m_gear.driver);
    const Transform X_GA = X_GC * m_gear.X_CA;
    at.X_GB = followerPose(X_GC, m_gear.ratio * driver.getOneQ(state, m_gear.driverQ));
    at.axisPoint = X_GA.p();
    at.axis = X_GA.z().asVec3();
    at.rate = m_gear.ratio * driver.getOneU(state, m_gear.driverQ);
    return at;
}

Vec3 BodyPlacement::angularVelocity() const {
    return carrierVelocity[0] + rate * axis;
}

Vec3 BodyPlacement::stationVelocity(const Vec3& p_B) const {
    // the carrier's point where the station is, plus the turn about the axis
    const Vec3 p_G = X_GB * p_B;
    return carrierVelocity[1] + carrierVelocity[0] % (p_G - carrierOrigin) +
           rate * axis % (p_G - axisPoint);
}

void BodyFrame::applyForceToStation(const SimTK::SimbodyMatterSubsystem& matter, const State& state,
                                    const BodyPlacement& at, const Vec3& p_B, const Vec3& f_G,
                                    SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                                    SimTK::Vector& mobilityForces) const {
    // f_G at the point of the carrier (a spatial force about its origin, in G), as Simbody's
    // applyForceToBodyPoint adds it
    const Vec3 p_G = at.X_GB * p_B;
    bodyForces[m_carrier] += SimTK::SpatialVec((p_G - at.carrierOrigin) % f_G, f_G);
    if (!m_follower) return;
    // virtual power f . v = f . v_C(p) + rate (a x r) . f, with r from the axis to p
    const double moment = ~at.axis * ((p_G - at.axisPoint) % f_G);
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
