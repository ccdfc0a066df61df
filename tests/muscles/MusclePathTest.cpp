// Muscle path geometry: closed-form moment arms, exact derivatives of the length, speeds.

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>

#include "MuscleTestSupport.h"
#include "handexo/muscles/HillMuscle.h"
#include "handexo/muscles/MusclePath.h"
#include "handexo/muscles/WrapObjectTypes.h"

namespace handexo {
namespace {

using test::deg;

PathPointSpec point(const std::string& body, Vec3 location) {
    PathPointSpec p;
    p.body = body;
    p.location = location;
    return p;
}

// one segment from a ground point to a point on a link that turns about ground z
const char* kSingleSegment = R"(<handexo version="1">
  <Body name="arm" mass="1" inertia="0.01 0.01 0.01 0 0 0"/>
  <PinJoint name="elbow" parent="ground" child="arm" axis="0 0 1" coordinate="q"/>
  <HillMuscle name="m" max_isometric_force="100" optimal_fiber_length="0.1"
              tendon_slack_length="0.1">
    <PathPoint body="ground" location="0.2 0 0.03"/>
    <PathPoint body="arm" location="0 -0.3 0"/>
  </HillMuscle>
</handexo>)";

TEST(MusclePath, SingleSegmentAcrossAPinHasTheClosedFormMomentArm) {
    const Registry r = test::muscleRegistry();
    const auto model = test::buildModel(kSingleSegment, r);
    const MusclePath path = model->findComponentAs<HillMuscle>("m")->bindPath(*model);
    ASSERT_EQ(path.getCoordinateNames(), std::vector<std::string>{"q"});
    // law of cosines: distances d1, d2 from the axis, angle (q - 90 deg) between them, offset dz
    const double d1 = 0.2, d2 = 0.3, dz = 0.03;
    for (double q : {-1.0, -0.3, 0.0, 0.4, 1.2, 2.5}) {
        SimTK::State s = model->initialState();
        test::setCoordinate(*model, s, "q", q);
        model->system().realize(s, SimTK::Stage::Position);
        const double theta = q - SimTK::Pi / 2;
        const double L = std::sqrt(d1 * d1 + d2 * d2 - 2 * d1 * d2 * std::cos(theta) + dz * dz);
        PathGeometry g;
        path.calcGeometry(s, g, false);
        EXPECT_NEAR(g.length, L, 1e-15);
        EXPECT_NEAR(path.calcLength(s), L, 1e-15);
        // r = -dL/dq = -d1 d2 sin(theta) / L: the lever arm of the line of action
        EXPECT_NEAR(g.momentArms[0], -d1 * d2 * std::sin(theta) / L, 1e-15) << "q = " << q;
    }
}

// a few poses of the hand (rad)
std::vector<std::map<std::string, double>> handPoses() {
    return {{},
            {{"mcp_flexion", deg(12.5)}},
            {{"mcp_flexion", deg(25)}},
            {{"mcp_flexion", deg(20)},
             {"mcp_abduction", deg(5)},
             {"pip_flexion", deg(30)},
             {"dip_flexion", deg(20)},
             {"cmc_flexion", deg(10)},
             {"cmc_abduction", deg(-10)},
             {"thumb_mcp_flexion", deg(15)}},
            {{"mcp_flexion", deg(60)}, {"mcp_abduction", deg(-10)}, {"cmc_flexion", deg(-30)}}};
}

SimTK::State poseState(const Model& model, const std::map<std::string, double>& pose) {
    SimTK::State s = model.initialState();
    for (const auto& [name, value] : pose) test::setCoordinate(model, s, name, value);
    model.system().realize(s, SimTK::Stage::Position);
    return s;
}

// Whether a muscle's path wraps over an ellipsoid: there its length is the polyline of a plane
// section, not a geodesic, so it is not stationary in the tangent points and the moment arm (the
// force's, OpenSim's) differs from -dL/dq (docs/wrapping-notes.md, "Not a geodesic")
bool wrapsOverAnEllipsoid(const Model& model, const Muscle& muscle) {
    for (const PathWrapSpec& w : muscle.pathWraps())
        if (model.findComponentAs<WrapEllipsoidObject>(w.wrap)) return true;
    return false;
}

TEST(MusclePath, MomentArmsAreMinusTheDerivativeOfTheLength) {
    // central differences of L(q), h = 1e-6 rad; agreement to 1e-6 relative, with a floor of
    // 1e-9 m absolute for arms below 1 mm; to 0.1 mm over an ellipsoid (Lee's 2ndmcp, 5 x 5 x
    // 6.5 mm: FDP and FDI_radial, measured 62 um at most on arms of 1-8 mm over these poses)
    const Registry r = test::muscleRegistry();
    const auto model = test::loadHand(r);
    const double h = 1e-6;
    for (const HillMuscle* muscle : model->componentsOf<HillMuscle>()) {
        const MusclePath path = muscle->bindPath(*model);
        const bool overEllipsoid = wrapsOverAnEllipsoid(*model, *muscle);
        for (const auto& pose : handPoses()) {
            SimTK::State s = poseState(*model, pose);
            PathGeometry g;
            path.calcGeometry(s, g, false);
            for (const CoordinateInfo& c : model->built().coordinates()) {
                const SimTK::QIndex qi = model->built().qIndex(s, c.name);
                const double q = s.getQ()[qi];
                s.updQ()[qi] = q + h;
                model->system().realize(s, SimTK::Stage::Position);
                const double ahead = path.calcLength(s);
                s.updQ()[qi] = q - h;
                model->system().realize(s, SimTK::Stage::Position);
                const double behind = path.calcLength(s);
                s.updQ()[qi] = q;
                const double numeric = -(ahead - behind) / (2 * h);
                const int i = path.findCoordinate(c.name);
                const double exact = i < 0 ? 0.0 : g.momentArms[i];
                EXPECT_NEAR(exact, numeric,
                            overEllipsoid ? 1e-4 : 1e-6 * std::max(std::abs(exact), 1e-3))
                    << muscle->name() << " about " << c.name;
                // a coordinate the path does not span does not change its length at all
                if (i < 0) {
                    EXPECT_EQ(ahead, behind) << muscle->name() << " " << c.name;
                }
            }
        }
    }
}

TEST(MusclePath, SpannedCoordinatesAreThoseBetweenThePathsBodies) {
    const Registry r = test::muscleRegistry();
    const auto model = test::loadHand(r);
    using Names = std::vector<std::string>;
    const std::map<std::string, Names> expected{
        {"EDC", {"mcp_flexion", "mcp_abduction", "pip_flexion", "dip_flexion"}},
        {"EI", {"mcp_flexion", "mcp_abduction", "pip_flexion", "dip_flexion"}},
        {"FDP", {"mcp_flexion", "mcp_abduction", "pip_flexion", "dip_flexion"}},
        {"FDS", {"mcp_flexion", "mcp_abduction", "pip_flexion"}},
        {"FDI_radial", {"mcp_flexion", "mcp_abduction"}},
        {"FDI_ulnar", {"mcp_flexion", "mcp_abduction", "cmc_flexion", "cmc_abduction"}}};
    for (const auto& [name, coordinates] : expected)
        EXPECT_EQ(model->findComponentAs<HillMuscle>(name)->bindPath(*model).getCoordinateNames(),
                  coordinates)
            << name;
}

TEST(MusclePath, LengtheningSpeedIsMinusMomentArmsTimesSpeeds) {
    const Registry r = test::muscleRegistry();
    const auto model = test::loadHand(r);
    std::mt19937 random(20240);
    std::uniform_real_distribution<double> speed(-3.0, 3.0);  // rad/s
    for (const auto& pose : handPoses()) {
        SimTK::State s = poseState(*model, pose);
        std::map<std::string, double> u;
        for (const CoordinateInfo& c : model->built().coordinates()) {
            u[c.name] = speed(random);
            s.updU()[model->built().uIndex(s, c.name)] = u[c.name];
        }
        model->system().realize(s, SimTK::Stage::Velocity);
        for (const HillMuscle* muscle : model->componentsOf<HillMuscle>()) {
            const MusclePath path = muscle->bindPath(*model);
            PathGeometry g;
            path.calcGeometry(s, g, true);
            double expected = 0;  // dL/dt = sum dL/dq qdot, and qdot = u on a pin
            for (int i = 0; i < static_cast<int>(g.momentArms.size()); ++i)
                expected -= g.momentArms[i] * u[path.getCoordinateNames()[i]];
            EXPECT_NEAR(g.lengtheningSpeed, expected, 1e-12) << muscle->name();
            EXPECT_NEAR(path.calcLengtheningSpeed(s), expected, 1e-12) << muscle->name();
        }
    }
}

TEST(MusclePath, GeometryListsPointsAndUnitSegmentDirections) {
    const Registry r = test::muscleRegistry();
    const auto model = test::loadHand(r);
    const SimTK::State s = poseState(*model, {{"mcp_flexion", deg(20)}});
    const MusclePath path = model->findComponentAs<HillMuscle>("FDP")->bindPath(*model);
    PathGeometry g;
    path.calcGeometry(s, g, false);
    ASSERT_EQ(static_cast<int>(g.points.size()), path.getNumPoints());
    ASSERT_EQ(g.directions.size(), g.points.size() - 1);
    double length = 0;
    for (std::size_t k = 0; k < g.directions.size(); ++k) {
        SimTK::Vec3 d(g.points[k + 1][0] - g.points[k][0], g.points[k + 1][1] - g.points[k][1],
                      g.points[k + 1][2] - g.points[k][2]);
        length += d.norm();
        const SimTK::Vec3 e(g.directions[k][0], g.directions[k][1], g.directions[k][2]);
        EXPECT_NEAR(e.norm(), 1.0, 1e-15);
        EXPECT_NEAR(SimTK::dot(e, d), d.norm(), 1e-15);
    }
    EXPECT_NEAR(g.length, length, 1e-15);
}

TEST(MusclePath, PathOnOneBodySpansNothing) {
    const Registry r = test::muscleRegistry();
    const auto model = test::loadHand(r);
    const MusclePath path =
        MusclePath::bind(model->built(), {point("hand", {0, 0, 0}), point("hand", {0, 0.1, 0})});
    EXPECT_TRUE(path.getCoordinateNames().empty());
    EXPECT_NEAR(path.calcLength(poseState(*model, {{"mcp_flexion", 1.0}})), 0.1, 1e-15);
}

TEST(MusclePath, BindingRejectsUnknownBodiesAndShortPaths) {
    const Registry r = test::muscleRegistry();
    const auto model = test::loadHand(r);
    EXPECT_THROW(
        MusclePath::bind(model->built(), {point("hand", {0, 0, 0}), point("nowhere", {0, 0, 0})}),
        std::out_of_range);
    EXPECT_THROW(MusclePath::bind(model->built(), {point("hand", {0, 0, 0})}), std::logic_error);
}

}  // namespace
}  // namespace handexo
