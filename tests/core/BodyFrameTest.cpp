#include <gtest/gtest.h>

#include "handexo/core/BodyFrame.h"

using namespace handexo;
using SimTK::Rotation;
using SimTK::State;
using SimTK::Transform;
using SimTK::Vec3;

namespace {

// A follower on a moving carrier: ground -> carrier (pin about x) and ground -> driver (pin about
// z). The follower turns about an axis fixed on the carrier by 1.7 times the driver's angle.
struct Rig {
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter{system};
    SimTK::MobilizedBodyIndex carrier, driver;
    GearFollower gear;
    std::unique_ptr<BodyFrame> follower;

    Rig() {
        const SimTK::Body::Rigid body(SimTK::MassProperties(1, Vec3(0.1, 0, 0), SimTK::Inertia(1)));
        SimTK::MobilizedBody::Pin c(matter.Ground(), Transform(Rotation(0.5, SimTK::YAxis)), body,
                                    Transform());
        SimTK::MobilizedBody::Pin d(matter.Ground(), Transform(Vec3(0, 0.2, 0)), body, Transform());
        carrier = c.getMobilizedBodyIndex();
        driver = d.getMobilizedBodyIndex();
        gear.driver = driver;
        gear.ratio = 1.7;
        gear.X_CA = Transform(Rotation(0.3, SimTK::XAxis), Vec3(0.01, -0.02, 0.03));
        gear.X_AB = Transform(Rotation(-0.4, SimTK::YAxis), Vec3(0.05, 0.0, -0.01));
        gear.mass = SimTK::MassProperties(0.2, Vec3(0.01, 0.02, 0.0), SimTK::Inertia(1e-3));
        follower = std::make_unique<BodyFrame>(BodyFrame::follower(carrier, gear));
        system.realizeTopology();
    }
    State state(double qc, double qd, double uc, double ud) const {
        State s = system.getDefaultState();
        s.updQ()[0] = qc;
        s.updQ()[1] = qd;
        s.updU()[0] = uc;
        s.updU()[1] = ud;
        system.realize(s, SimTK::Stage::Velocity);
        return s;
    }
};

}  // namespace

TEST(BodyFrame, MobilizedFrameIsTheBodyItself) {
    Rig rig;
    const State s = rig.state(0.3, -0.2, 1.1, 0.7);
    const BodyFrame frame = BodyFrame::mobilized(rig.carrier);
    const SimTK::MobilizedBody& body = rig.matter.getMobilizedBody(rig.carrier);
    EXPECT_FALSE(frame.isFollower());
    EXPECT_LT((frame.calcPose(rig.matter, s).toMat44() - body.getBodyTransform(s).toMat44()).norm(),
              1e-15);
    const Vec3 p(0.1, 0.2, 0.3);
    EXPECT_LT((frame.calcPlacement(rig.matter, s).stationVelocity(p) -
               body.findStationVelocityInGround(s, p))
                  .norm(),
              1e-15);
}

TEST(BodyFrame, FollowerPoseTurnsAboutTheCarrierAxisByRatioTimesTheDriver) {
    Rig rig;
    const State s = rig.state(0.3, -0.2, 0, 0);
    const Transform X_GC = rig.matter.getMobilizedBody(rig.carrier).getBodyTransform(s);
    const Transform expected =
        X_GC * rig.gear.X_CA * Transform(Rotation(1.7 * -0.2, SimTK::ZAxis)) * rig.gear.X_AB;
    EXPECT_LT((rig.follower->calcPose(rig.matter, s).toMat44() - expected.toMat44()).norm(), 1e-14);
    EXPECT_DOUBLE_EQ(rig.follower->calcFollowerAngle(rig.matter, s), 1.7 * -0.2);
    // the axis frame does not turn with the follower
    const State s2 = rig.state(0.3, 0.9, 0, 0);
    EXPECT_LT((rig.follower->calcAxisFrame(rig.matter, s).toMat44() -
               rig.follower->calcAxisFrame(rig.matter, s2).toMat44())
                  .norm(),
              1e-15);
}

TEST(BodyFrame, FollowerVelocitiesAreTheTimeDerivativesOfItsPose) {
    Rig rig;
    const double qc = 0.3, qd = -0.2, uc = 1.1, ud = 0.7, h = 1e-6;
    const State s = rig.state(qc, qd, uc, ud);
    const Vec3 p(0.02, -0.03, 0.04);
    // central differences along the motion q(t) = q + u t
    const Transform Xp =
        rig.follower->calcPose(rig.matter, rig.state(qc + uc * h, qd + ud * h, 0, 0));
    const Transform Xm =
        rig.follower->calcPose(rig.matter, rig.state(qc - uc * h, qd - ud * h, 0, 0));
    const Vec3 v = (Xp * p - Xm * p) / (2 * h);
    EXPECT_LT((rig.follower->calcPlacement(rig.matter, s).stationVelocity(p) - v).norm(), 1e-8);
    // w x from dR/dt R^T
    const SimTK::Mat33 dR = (Xp.R().asMat33() - Xm.R().asMat33()) / (2 * h);
    const SimTK::Mat33 W = dR * ~rig.follower->calcPose(rig.matter, s).R().asMat33();
    const Vec3 w(W(2, 1), W(0, 2), W(1, 0));
    EXPECT_LT((rig.follower->calcPlacement(rig.matter, s).angularVelocity() - w).norm(), 1e-8);
}

TEST(BodyFrame, AppliedForceDoesTheWorkOfTheForceAtThePoint) {
    Rig rig;
    const State s = rig.state(0.3, -0.2, 1.1, 0.7);
    const Vec3 p(0.02, -0.03, 0.04), f(0.5, -1.5, 2.0);
    SimTK::Vector_<SimTK::SpatialVec> bodyForces(rig.matter.getNumBodies(),
                                                 SimTK::SpatialVec(Vec3(0), Vec3(0)));
    SimTK::Vector mobilityForces(rig.matter.getNumMobilities(), 0.0);
    rig.follower->applyForceToStation(rig.matter, s, rig.follower->calcPlacement(rig.matter, s), p,
                                      f, bodyForces, mobilityForces);
    // power of the generalized forces = power of f at the moving point
    double power = ~mobilityForces * s.getU();
    for (SimTK::MobodIndex b(0); b < rig.matter.getNumBodies(); ++b) {
        const SimTK::SpatialVec& V = rig.matter.getMobilizedBody(b).getBodyVelocity(s);
        power += ~bodyForces[b][0] * V[0] + ~bodyForces[b][1] * V[1];
    }
    const double expected = ~f * rig.follower->calcPlacement(rig.matter, s).stationVelocity(p);
    EXPECT_NEAR(power, expected, 1e-12 * std::abs(expected));
    EXPECT_NE(mobilityForces[1], 0.0) << "the driver feels the moment about the axis";
}

TEST(BodyFrame, ReflectedInertiaOfAPointMassIsRatioSquaredMR2) {
    GearFollower gear;
    gear.ratio = -2;
    // the axis through the body origin along B's y (A's z = B's y)
    gear.X_AB = Transform(Rotation(SimTK::Pi / 2, SimTK::XAxis));
    // (Simbody's inertia is about the body origin: a point mass's own)
    const Vec3 com(0.05, 0.7, 0);
    gear.mass = SimTK::MassProperties(0.3, com, SimTK::Inertia::pointMassAt(com, 0.3));
    ASSERT_LT((gear.X_AB.R() * Vec3(0, 1, 0) - Vec3(0, 0, 1)).norm(), 1e-15);
    EXPECT_NEAR(reflectedInertia(gear), 4 * 0.3 * 0.05 * 0.05, 1e-15);
}

TEST(BodyFrame, FixedToGroundFollowsWeldsOnly) {
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter(system);
    const SimTK::Body::Rigid body(SimTK::MassProperties(1, Vec3(0), SimTK::Inertia(1)));
    SimTK::MobilizedBody::Weld welded(matter.Ground(), body);
    SimTK::MobilizedBody::Weld onWeld(welded, body);
    SimTK::MobilizedBody::Pin pin(onWeld, body);
    SimTK::MobilizedBody::Weld onPin(pin, body);
    EXPECT_TRUE(isFixedToGround(matter, SimTK::GroundIndex));
    EXPECT_TRUE(isFixedToGround(matter, onWeld.getMobilizedBodyIndex()));
    EXPECT_FALSE(isFixedToGround(matter, pin.getMobilizedBodyIndex()));
    EXPECT_FALSE(isFixedToGround(matter, onPin.getMobilizedBodyIndex()));
}
