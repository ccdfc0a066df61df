#include "RingBushingImpl.h"

namespace handexo {

using SimTK::GeneralForceSubsystem;
using SimTK::MobilizedBody;
using SimTK::Real;
using SimTK::SpatialVec;
using SimTK::Stage;
using SimTK::State;
using SimTK::Transform;
using SimTK::Vector;
using SimTK::Vector_;

RingBushingImpl::RingBushingImpl(const GeneralForceSubsystem& forces, const BodyFrame& ring,
                                 const Transform& X_RF, const BodyFrame& finger,
                                 StateParameter stiffness, StateParameter damping,
                                 bool frameOnFinger)
    : m_forces(forces),
      m_ring(ring),
      m_finger(finger),
      m_matter(forces.getMultibodySystem().getMatterSubsystem()),
      m_X_RF(X_RF),
      m_stiffness(stiffness),
      m_damping(damping),
      m_frameOnFinger(frameOnFinger) {}

void RingBushingImpl::realizeTopology(State& state) const {
    m_stationIndex = allocateDiscrete(m_forces, state, Stage::Instance, SimTK::Vec3(0));
    m_fingerFrameIndex = allocateDiscrete(m_forces, state, Stage::Instance, SimTK::Quaternion());
    m_energyIndex = m_forces.allocateZ(state, Vector(1, 0.0));
    m_evaluatedIndex =
        m_forces.allocateLazyCacheEntry(state, Stage::Velocity, new SimTK::Value<Evaluated>());
}

const RingBushingImpl::Evaluated& RingBushingImpl::evaluate(const State& state) const {
    auto& cached =
        SimTK::Value<Evaluated>::updDowncast(m_forces.updCacheEntry(state, m_evaluatedIndex)).upd();
    if (!m_forces.isCacheValueRealized(state, m_evaluatedIndex)) {
        cached.k = calcKinematics(state);
        const SimTK::Vec3& K = m_stiffness.getVec3(state);
        const SimTK::Vec3& C = m_damping.getVec3(state);
        // eq. 2, force of the finger on the ring
        cached.f_F = K.elementwiseMultiply(cached.k.d) + C.elementwiseMultiply(cached.k.dDot);
        m_forces.markCacheValueRealized(state, m_evaluatedIndex);
    }
    return cached;
}

RingBushingImpl::Kinematics RingBushingImpl::calcKinematics(const State& state) const {
    Kinematics k;
    k.ring = m_ring.calcPlacement(m_matter, state);
    k.finger = m_finger.calcPlacement(m_matter, state);
    const Transform& X_GR = k.ring.X_GB;
    const Transform& X_GP = k.finger.X_GB;
    k.p_PS = getFingerStation(state);
    const SimTK::Vec3 p_GS = X_GP * k.p_PS, p_GR = X_GR * m_X_RF.p();
    const SimTK::Vec3 r_G = p_GS - p_GR;
    k.X_GF = calcRingFrame(state, X_GR, X_GP);
    const SimTK::Rotation& R_GF = k.X_GF.R();
    k.d = ~R_GF * r_G;
    const SimTK::Vec3 v_GS = k.finger.stationVelocity(k.p_PS);
    const SimTK::Vec3 v_GR = k.ring.stationVelocity(m_X_RF.p());
    const SimTK::Vec3 w_GF =
        m_frameOnFinger ? k.finger.angularVelocity() : k.ring.angularVelocity();
    // rate seen from the frame: relative velocity less the frame's rotation
    k.dDot = ~R_GF * (v_GS - v_GR - w_GF % r_G);
    // the two application points: on the frame's body, the point coincident with the other one
    if (m_frameOnFinger) {
        k.onRing = m_X_RF.p();
        k.onFinger = ~X_GP * p_GR;
    } else {
        k.onRing = ~X_GR * p_GS;
        k.onFinger = k.p_PS;
    }
    return k;
}

void RingBushingImpl::calcForce(const State& state, Vector_<SpatialVec>& bodyForces,
                                Vector_<SimTK::Vec3>&, Vector& mobilityForces) const {
    const Evaluated& e = evaluate(state);
    const SimTK::Vec3 f_G = e.k.X_GF.R() * e.f_F;
    m_ring.applyForceToStation(m_matter, state, e.k.ring, e.k.onRing, f_G, bodyForces,
                               mobilityForces);
    m_finger.applyForceToStation(m_matter, state, e.k.finger, e.k.onFinger, -f_G, bodyForces,
                                 mobilityForces);
}

Real RingBushingImpl::calcPotentialEnergy(const State& state) const {
    const Evaluated& e = evaluate(state);
    const SimTK::Vec3& K = m_stiffness.getVec3(state);
    return 0.5 * ~e.k.d * K.elementwiseMultiply(e.k.d);
}

void RingBushingImpl::realizeAcceleration(const State& state) const {
    const Evaluated& e = evaluate(state);
    const SimTK::Vec3& C = m_damping.getVec3(state);
    m_forces.updZDot(state)[m_energyIndex] = ~e.k.dDot * C.elementwiseMultiply(e.k.dDot);
}

void RingBushingImpl::placeFingerStation(State& state) const {
    const Transform X_GR = m_ring.calcPose(m_matter, state);
    const Transform X_GP = m_finger.calcPose(m_matter, state);
    const SimTK::Vec3 p_GFo = X_GR * m_X_RF.p();
    const SimTK::Rotation R_GF = X_GR.R() * m_X_RF.R();
    const SimTK::Rotation R_PF = ~X_GP.R() * R_GF;
    const SimTK::Vec3 p_PS = ~X_GP * p_GFo;
    // (writing an Instance-stage value invalidates the positions read above)
    updDiscrete<SimTK::Vec3>(m_forces, state, m_stationIndex) = p_PS;
    updDiscrete<SimTK::Quaternion>(m_forces, state, m_fingerFrameIndex) =
        R_PF.convertRotationToQuaternion();
}

RingBushingOutputs RingBushingImpl::calcOutputs(const State& state) const {
    const Evaluated& e = evaluate(state);
    const SimTK::Vec3& K = m_stiffness.getVec3(state);
    const SimTK::Vec3& C = m_damping.getVec3(state);
    RingBushingOutputs out;
    out.deflection = fromSimTK(e.k.d);
    out.deflectionRate = fromSimTK(e.k.dDot);
    out.forceInRing = fromSimTK(e.f_F);
    out.forceInGround = fromSimTK(e.k.X_GF.R() * e.f_F);
    out.potentialEnergy = 0.5 * ~e.k.d * K.elementwiseMultiply(e.k.d);
    out.power = ~e.k.dDot * C.elementwiseMultiply(e.k.dDot);
    const SimTK::Vec3 f_G = e.k.X_GF.R() * e.f_F;
    out.powerOnRing = ~f_G * e.k.ring.stationVelocity(e.k.onRing);
    out.powerOnFinger = -(~f_G * e.k.finger.stationVelocity(e.k.onFinger));
    out.dissipatedEnergy = m_forces.getZ(state)[m_energyIndex];
    return out;
}

SimTK::Vec3 RingBushingImpl::getFingerStation(const State& state) const {
    return getDiscrete<SimTK::Vec3>(m_forces, state, m_stationIndex);
}

}  // namespace handexo

namespace handexo {

SimTK::Transform RingBushingImpl::calcRingFrame(const State& state) const {
    return calcRingFrame(state, m_ring.calcPose(m_matter, state),
                         m_frameOnFinger ? m_finger.calcPose(m_matter, state) : Transform());
}

SimTK::Transform RingBushingImpl::calcRingFrame(const State& state, const Transform& X_GR,
                                                const Transform& X_GP) const {
    // the frame's axes turn with the ring body, or with the finger
    if (!m_frameOnFinger) return X_GR * m_X_RF;
    const SimTK::Rotation R_PF(getDiscrete<SimTK::Quaternion>(m_forces, state, m_fingerFrameIndex));
    return Transform(X_GP.R() * R_PF, X_GR * m_X_RF.p());
}

}  // namespace handexo
