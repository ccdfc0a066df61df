// Conditional and moving path points through the component model: a via point switching in and
// out (the length continuous where OpenSim's is), a moving point's length derivative, speed and
// force against finite differences and power.

#include <gtest/gtest.h>

#include <cmath>

#include "MuscleTestSupport.h"
#include "handexo/muscles/HillMuscle.h"
#include "handexo/muscles/MusclePath.h"

namespace handexo {
namespace {

using test::number;

// an arm turning about z at the origin (q) and a hand turning about z at the arm's (0, -0.3, 0)
// (q2, range [-1, 1]); a muscle with the given path
std::string armAndHand(const std::string& path) {
    return R"(<handexo version="1">
  <Body name="arm" mass="1" inertia="0.01 0.01 0.01 0 0 0"/>
  <PinJoint name="elbow" parent="ground" child="arm" axis="0 0 1" coordinate="q"/>
  <Body name="hand" mass="0.5" inertia="0.01 0.01 0.01 0 0 0"/>
  <PinJoint name="wrist" parent="arm" child="hand" location_in_parent="0 -0.3 0" axis="0 0 1"
            coordinate="q2" range_min="-1" range_max="1"/>
  <HillMuscle name="m" max_isometric_force="100" optimal_fiber_length="0.1" tendon_slack_length="0.1">
)" + path + R"(
  </HillMuscle>
</handexo>
)";
}

struct Built {
    Registry registry = test::muscleRegistry();
    std::unique_ptr<Model> model;
    MusclePath path;
    explicit Built(const std::string& xml)
        : model(test::buildModel(xml, registry)),
          path(model->findComponentAs<HillMuscle>("m")->bindPath(*model)) {}

    SimTK::State at(double q, double q2 = 0, double u = 0, double u2 = 0) const {
        SimTK::State s = model->initialState();
        test::setCoordinate(*model, s, "q", q);
        test::setCoordinate(*model, s, "q2", q2);
        s.updU()[model->built().uIndex(s, "q")] = u;
        s.updU()[model->built().uIndex(s, "q2")] = u2;
        model->system().realize(s, SimTK::Stage::Velocity);
        return s;
    }
    double length(double q, double q2 = 0) const { return path.calcLength(at(q, q2)); }
};

// OpenSim's ConditionalPathPoint is in the path for lo - 1e-5 <= q <= hi + 1e-5
constexpr double kTolerance = 1e-5;

// a via point on the arm, in the path for q in [0.5, 1.5]; placed at the lower switch on the
// straight line from the origin to the insertion, half way, so that switching it in there
// changes nothing
std::string viaPointPath() {
    const SimTK::Vec3 origin(0.2, 0.1, 0), insertion_B(0, -0.3, 0);
    const SimTK::Rotation R(0.5 - kTolerance, SimTK::ZAxis);
    const SimTK::Vec3 via_B = ~R * (origin + 0.5 * (R * insertion_B - origin));
    return R"(    <PathPoint body="ground" location="0.2 0.1 0"/>
    <ConditionalPathPoint body="arm" location=")" +
           number(via_B[0]) + " " + number(via_B[1]) + " " + number(via_B[2]) +
           R"(" coordinate="q" range="0.5 1.5"/>
    <PathPoint body="arm" location="0 -0.3 0"/>)";
}

TEST(PathPoints, AConditionalPointIsInThePathWithinItsRange) {
    const Built b(armAndHand(viaPointPath()));
    PathGeometry g;
    for (double q : {0.3, 0.5 - 2 * kTolerance, 1.5 + 2 * kTolerance, 2.0}) {
        b.path.calcGeometry(b.at(q), g, false);
        EXPECT_EQ(g.points.size(), 2u) << q;
        EXPECT_EQ(g.tags[1].index, 2) << q;  // the insertion keeps its place in the list
    }
    for (double q : {0.5 - kTolerance / 2, 1.0, 1.5 + kTolerance / 2}) {
        b.path.calcGeometry(b.at(q), g, false);
        EXPECT_EQ(g.points.size(), 3u) << q;
        EXPECT_EQ(g.tags[1].index, 1) << q;
    }
}

TEST(PathPoints, TheLengthIsContinuousWhereTheViaPointSwitchesOnTheLine) {
    const Built b(armAndHand(viaPointPath()));
    // at the lower switch the via point lies on the straight path: L is continuous (to the
    // change of q across the switch, |dL/dq| dq) ...
    const double lo = 0.5 - kTolerance, dq = 1e-9;
    EXPECT_NEAR(b.length(lo - dq), b.length(lo + dq), 1e-9);
    // ... while at the upper switch it is off the line, and L jumps by the detour, as OpenSim's
    const double hi = 1.5 + kTolerance;
    const SimTK::State inside = b.at(hi), outside = b.at(hi + dq);
    PathGeometry g;
    b.path.calcGeometry(inside, g, false);
    ASSERT_EQ(g.points.size(), 3u);
    auto distance = [&](int i, int j) {
        double d2 = 0;
        for (int k = 0; k < 3; ++k) d2 += std::pow(g.points[i][k] - g.points[j][k], 2);
        return std::sqrt(d2);
    };
    const double detour = distance(0, 1) + distance(1, 2) - distance(0, 2);
    EXPECT_GT(detour, 1e-3);
    EXPECT_NEAR(b.path.calcLength(inside) - b.path.calcLength(outside), detour, 1e-8);
}

TEST(PathPoints, AWrapsRangeFollowsThePointsInThePath) {
    // a cylinder on the arm over the segment between the via point and the insertion (points 2
    // and 3): with the via point out, the range shrinks to point 3 alone and nothing wraps
    std::string path = viaPointPath() + R"(
    <PathWrap wrap="c" range="2 3"/>)";
    std::string xml = armAndHand(path);
    xml.replace(xml.find("  <HillMuscle"), 0,
                "  <WrapCylinder name=\"c\" body=\"arm\" translation=\"0.056 -0.227 0\" "
                "radius=\"0.02\" length=\"0.1\"/>\n");
    const Built b(xml);
    PathGeometry g;
    b.path.calcGeometry(b.at(1.0), g, false);
    bool wrapped = false;
    for (const PathPointTag& t : g.tags) wrapped = wrapped || t.kind != WrappedPointKind::PathPoint;
    EXPECT_TRUE(wrapped);
    b.path.calcGeometry(b.at(0.2), g, false);
    EXPECT_EQ(g.points.size(), 2u);
}

// a moving point on the arm: x = 0.05 + 0.02 q2 + 0.01 q2^2 of the wrist, y a spline of the
// elbow, z constant
const char* kMovingPath = R"(    <PathPoint body="ground" location="0.2 0.1 0.01"/>
    <MovingPathPoint body="arm" x_coordinate="q2" y_coordinate="q">
      <Function type="polynomial" coefficients="0.01 0.02 0.05"/>
      <Function type="simm_spline" x="-1 0 1 2" y="-0.1 -0.15 -0.12 -0.18"/>
      <Function type="constant" value="0.02"/>
    </MovingPathPoint>
    <PathPoint body="hand" location="0.01 -0.05 0"/>)";

TEST(PathPoints, AMovingPointsMomentArmsAreMinusTheLengthsDerivatives) {
    const Built b(armAndHand(kMovingPath));
    ASSERT_EQ(b.path.getCoordinateNames(), (std::vector<std::string>{"q", "q2"}));
    const double h = 1e-6;
    for (const auto& [q, q2] : {std::pair{0.1, -0.3}, {0.7, 0.4}, {1.4, 0.9}, {-0.5, -0.8}}) {
        PathGeometry g;
        b.path.calcGeometry(b.at(q, q2), g, false);
        const double dLdq = (b.length(q + h, q2) - b.length(q - h, q2)) / (2 * h);
        const double dLdq2 = (b.length(q, q2 + h) - b.length(q, q2 - h)) / (2 * h);
        EXPECT_NEAR(g.momentArms[0], -dLdq, 1e-9) << q << " " << q2;
        EXPECT_NEAR(g.momentArms[1], -dLdq2, 1e-9) << q << " " << q2;
    }
}

TEST(PathPoints, AMovingPointOnlyReadsItsCoordinateWithinItsRange) {
    // q2 beyond its range [-1, 1]: the point stays where it is at 1, and adds nothing to the
    // moment arm about q2 but what the hand's own turning gives
    const Built b(armAndHand(kMovingPath));
    const double h = 1e-6;
    PathGeometry g;
    b.path.calcGeometry(b.at(0.3, 1.2), g, false);
    EXPECT_EQ(g.points[1], [&] {
        PathGeometry at1;
        b.path.calcGeometry(b.at(0.3, 1.0), at1, false);
        return at1.points[1];
    }());
    EXPECT_NEAR(g.momentArms[1], -(b.length(0.3, 1.2 + h) - b.length(0.3, 1.2 - h)) / (2 * h),
                1e-9);
}

TEST(PathPoints, AMovingPointsLengtheningSpeedIsTheLengthsRateOfChange) {
    const Built b(armAndHand(kMovingPath));
    const double q = 0.6, q2 = 0.2, u = 1.3, u2 = -2.1, dt = 1e-6;
    const double speed = b.path.calcLengtheningSpeed(b.at(q, q2, u, u2));
    const double numeric =
        (b.length(q + u * dt, q2 + u2 * dt) - b.length(q - u * dt, q2 - u2 * dt)) / (2 * dt);
    EXPECT_NEAR(speed, numeric, 1e-9);
    PathGeometry g;
    b.path.calcGeometry(b.at(q, q2, u, u2), g, true);
    EXPECT_NEAR(g.lengtheningSpeed, speed, 1e-15);
    EXPECT_NEAR(speed, -g.momentArms[0] * u - g.momentArms[1] * u2, 1e-12);
}

TEST(PathPoints, AMovingPointsForceIsTensionTimesMomentArmsWithItsOwnShare) {
    const Built b(armAndHand(kMovingPath));
    SimTK::State s = b.at(0.6, 0.2, 1.3, -2.1);
    const double T = 30;
    b.model->findComponentAs<HillMuscle>("m")->bindTension(*b.model).set(s, T);
    b.model->system().realize(s, SimTK::Stage::Velocity);
    const SimTK::Force& force =
        b.model->built().forces().getForce(b.model->built().forceIndex("m"));
    SimTK::Vector_<SimTK::SpatialVec> bodyForces(b.model->matter().getNumBodies(),
                                                 SimTK::SpatialVec(SimTK::Vec3(0), SimTK::Vec3(0)));
    SimTK::Vector_<SimTK::Vec3> particles(0);
    SimTK::Vector mobility(s.getNU(), 0.0);
    force.calcForceContribution(s, bodyForces, particles, mobility);
    EXPECT_NE(mobility.norm(), 0.0);  // the moving point's own generalized force
    SimTK::Vector Q;
    b.model->matter().multiplyBySystemJacobianTranspose(s, bodyForces, Q);
    Q += mobility;
    PathGeometry g;
    b.path.calcGeometry(s, g, true);
    EXPECT_NEAR(Q[b.model->built().uIndex(s, "q")], T * g.momentArms[0], 1e-12);
    EXPECT_NEAR(Q[b.model->built().uIndex(s, "q2")], T * g.momentArms[1], 1e-12);
    EXPECT_NEAR(~Q * s.getU(), -T * g.lengtheningSpeed, 1e-12);
}

}  // namespace
}  // namespace handexo
