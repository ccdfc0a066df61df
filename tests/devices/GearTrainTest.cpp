#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "DeviceTestUtil.h"
#include "handexo/core/ModelOutputs.h"
#include "handexo/core/ModelSummary.h"
#include "handexo/core/SystemBuilder.h"
#include "handexo/devices/GearTrain.h"

using namespace handexo;

namespace {
std::string withForm(const std::string& xml, const std::string& form) {
    std::string out = xml;
    out.replace(out.find("<GearTrain name=\"gears\">"), 24,
                "<GearTrain name=\"gears\" form=\"" + form + "\">");
    return out;
}

// motor angle and the two driven angles over 0.5 s from the motor turning at 1 rad/s (gravity
// swings the off-axis centres of mass), and the energy drift
struct Swing {
    std::vector<double> angles;  // motor, index, thumb at each 10 ms
    double energy0 = 0, energyDrift = 0;
};
Swing swing(const Model& m) {
    const SystemBuilder& built = m.built();
    SimTK::State s = m.initialState();
    for (const char* c : {"motor_angle", "index_angle", "thumb_angle"}) {
        const CoordinateInfo& info = built.coordinate(c);
        if (!info.isFollower()) s.updU()[built.uIndex(s, c)] = c[0] == 'i' ? -1.0 : 1.0;
    }
    SimTK::RungeKuttaMersonIntegrator integrator(m.system());
    integrator.setAccuracy(1e-10);
    integrator.setConstraintTolerance(1e-12);
    SimTK::TimeStepper stepper(m.system(), integrator);
    stepper.initialize(s);
    const double energy0 = m.system().calcEnergy(integrator.getState());
    Swing out;
    out.energy0 = energy0;
    for (int k = 1; k <= 50; ++k) {
        stepper.stepTo(0.01 * k);
        const SimTK::State& x = integrator.getState();
        for (const char* c : {"motor_angle", "index_angle", "thumb_angle"})
            out.angles.push_back(built.getCoordinateValue(x, c));
        out.energyDrift = std::max(out.energyDrift, std::abs(m.system().calcEnergy(x) - energy0));
    }
    return out;
}
}  // namespace

TEST(GearTrain, LeavesOneIndependentDegreeOfFreedom) {
    const auto r = test::deviceRegistry();
    Model m(readModelString(test::threeGears(), r), r);
    const auto summary = summarizeModel(m);
    EXPECT_EQ(summary["mobilities"], 3);
    EXPECT_EQ(summary["independent_dofs"], 1);
    EXPECT_EQ(summary["independent_dofs_exoskeleton"], 1);
    EXPECT_EQ(summary["constraint_equations"], 2);
}

TEST(GearTrain, CouplingHoldsExactlyOverAForwardSimulation) {
    const auto r = test::deviceRegistry();
    Model m(readModelString(test::threeGears(), r), r);
    // the train moving: motor +1 rad/s, index -1, thumb +1, as the constraints require
    const Swing run = swing(m);
    double maxError = 0, maxAngle = 0;
    for (std::size_t k = 0; k + 2 < run.angles.size(); k += 3) {
        const double t = run.angles[k];
        // motor +t, index part -t, thumb part +t
        maxError =
            std::max({maxError, std::abs(run.angles[k + 1] + t), std::abs(run.angles[k + 2] - t)});
        maxAngle = std::max(maxAngle, std::abs(t));
    }
    EXPECT_LT(maxError, 1e-9);
    EXPECT_GT(maxAngle, 0.1) << "the gears should have turned";
    // no dissipation: the coupled train conserves energy
    EXPECT_LT(run.energyDrift, 1e-8 * std::abs(run.energy0) + 1e-12);
}

TEST(GearTrain, ReportsUnknownCoordinatesAtTheMeshLine) {
    const auto r = test::deviceRegistry();
    const std::string xml = test::modelXml(
        "<Body name=\"a\" mass=\"1\" inertia=\"1 1 1 0 0 0\"/>\n"
        "<PinJoint name=\"pa\" parent=\"ground\" child=\"a\" coordinate=\"qa\"/>\n"
        "<GearTrain name=\"gears\">\n"
        "  <Mesh driver=\"qa\" driven=\"qb\"/>\n"
        "  <Mesh driver=\"qa\" driven=\"qa\" ratio=\"0\"/>\n"
        "</GearTrain>");
    const std::string message =
        test::inputErrorOf([&] { Model m(readModelString(xml, r, "g.xml"), r); });
    EXPECT_NE(message.find("g.xml:6: error: GearTrain 'gears': Mesh ratio must be non-zero"),
              std::string::npos)
        << message;
    EXPECT_NE(message.find("g.xml:6: error: GearTrain 'gears': Mesh couples 'qa' to itself"),
              std::string::npos)
        << message;
}

TEST(GearTrain, ReportsCoordinatesNoJointHas) {
    const auto r = test::deviceRegistry();
    const std::string xml = test::modelXml(
        "<Body name=\"a\" mass=\"1\" inertia=\"1 1 1 0 0 0\"/>\n"
        "<PinJoint name=\"pa\" parent=\"ground\" child=\"a\" coordinate=\"qa\"/>\n"
        "<GearTrain name=\"gears\">\n"
        "  <Mesh driver=\"qa\" driven=\"qb\"/>\n"
        "</GearTrain>");
    EXPECT_EQ(test::inputErrorOf([&] { Model m(readModelString(xml, r, "g.xml"), r); }),
              "g.xml:5: error: GearTrain 'gears': Mesh names coordinate 'qb', which no joint of "
              "the model has");
}

TEST(GearTrain, LinearFormMovesExactlyAsTheCoordinateCoupler) {
    const auto r = test::deviceRegistry();
    Model coupler(readModelString(test::threeGears(), r), r);
    Model linear(readModelString(withForm(test::threeGears(), "linear"), r), r);
    const Swing a = swing(coupler), b = swing(linear);
    ASSERT_EQ(a.angles.size(), b.angles.size());
    for (std::size_t i = 0; i < a.angles.size(); ++i) EXPECT_NEAR(a.angles[i], b.angles[i], 1e-9);
    EXPECT_GT(std::abs(a.angles.back()), 0.1);
    EXPECT_EQ(summarizeModel(linear)["independent_dofs_exoskeleton"], 1);
}

TEST(GearTrain, ReducedFormHasOneMobilityAndNoConstraint) {
    const auto r = test::deviceRegistry();
    Model m(readModelString(withForm(test::threeGears(), "reduced"), r), r);
    const auto summary = summarizeModel(m);
    EXPECT_EQ(summary["mobilities"], 1);
    EXPECT_EQ(summary["constraint_equations"], 0);
    EXPECT_EQ(summary["independent_dofs_exoskeleton"], 1);
    const SystemBuilder& built = m.built();
    EXPECT_TRUE(built.frame("thumb_part").isFollower());
    EXPECT_EQ(built.coordinate("thumb_angle").follows, "motor_angle");
    EXPECT_EQ(built.coordinate("thumb_angle").ratio, 1.0);  // (-1) * (-1) through the chain
    // the index part's moment of inertia about its own axis: I_yy + m r^2 (ratio^2 = 1)
    const auto& followers = summary["constraints"][0]["followers"];
    ASSERT_EQ(followers.size(), 2u);
    EXPECT_EQ(followers[0]["body"], "index_part");
    EXPECT_NEAR(followers[0]["reflected_inertia"].get<double>(), 5.56e-5 + 0.0295 * 0.02 * 0.02,
                1e-15);
    EXPECT_EQ(summary["coordinates"][1]["follows"]["coordinate"], "motor_angle");
    EXPECT_THROW(built.bodyIndex("index_part"), std::logic_error);
    EXPECT_THROW(built.uIndex(m.initialState(), "index_angle"), std::logic_error);
}

TEST(GearTrain, AMarkerOnAFollowerTurnsWithIt) {
    const auto r = test::deviceRegistry();
    Model m(readModelString(withForm(test::threeGears("<Marker name=\"tip\" body=\"index_part\" "
                                                      "location=\"0.03 0 0\"/>\n"),
                                     "reduced"),
                            r),
            r);
    SimTK::State s = m.initialState();
    s.updQ()[m.built().qIndex(s, "motor_angle")] = 0.3;  // the index part turns by -0.3 about y
    m.system().realize(s, SimTK::Stage::Position);
    const SimTK::Vec3 p = m.built().calcStationLocation(s, "tip");
    const SimTK::Vec3 expected = SimTK::Rotation(-0.3, SimTK::YAxis) * SimTK::Vec3(0.03, 0, 0);
    EXPECT_LT((p - expected).norm(), 1e-15);
    EXPECT_EQ(m.built().station("tip").body, "index_part");
}

TEST(GearTrain, ReducedFormMovesExactlyAsTheConstrainedForm) {
    // gravity lies in the gears' plane, so the followers' weights turn the train: their
    // reflected inertia and their weight through the gears must reproduce the constrained motion
    const auto r = test::deviceRegistry();
    Model linear(readModelString(withForm(test::threeGears(), "linear"), r), r);
    Model reduced(readModelString(withForm(test::threeGears(), "reduced"), r), r);
    const Swing a = swing(linear), b = swing(reduced);
    ASSERT_EQ(a.angles.size(), b.angles.size());
    double largest = 0;
    for (std::size_t i = 0; i < a.angles.size(); ++i) {
        EXPECT_NEAR(a.angles[i], b.angles[i], 1e-8) << i;
        largest = std::max(largest, std::abs(a.angles[i]));
    }
    EXPECT_GT(largest, 0.2) << "the gears should have turned";
    // the reduced train keeps Simbody's energy balance: reflected kinetic energy plus the
    // followers' potential energy
    EXPECT_LT(b.energyDrift, 1e-9);
}

TEST(GearTrain, ReducedFormWithoutGravityKeepsTheFollowersWeightless) {
    const auto r = test::deviceRegistry();
    std::string xml = withForm(test::threeGears(), "reduced");
    xml.erase(xml.find("<Gravity"),
              xml.find("/>", xml.find("<Gravity")) + 2 - xml.find("<Gravity"));
    Model m(readModelString(xml, r), r);
    EXPECT_THROW(m.built().forceIndex("gears"), std::out_of_range);
    // a free train coasts at constant speed
    const Swing s = swing(m);
    EXPECT_NEAR(s.angles[3 * 49], 0.5, 1e-9);
}

TEST(GearTrain, ReducedFormNeedsAGroundFixedCarrier) {
    const auto r = test::deviceRegistry();
    std::string xml = withForm(test::threeGears(), "reduced");
    xml.replace(xml.find("<WeldJoint name=\"mount\""), 10, "<PinJoint ");
    const std::string message =
        test::inputErrorOf([&] { Model m(readModelString(xml, r, "g.xml"), r); });
    EXPECT_NE(message.find("GearTrain 'gears': form=\"reduced\" needs the gears' carrier"),
              std::string::npos)
        << message;
}

TEST(GearTrain, ReducedFormReportsALoopAndAMotorOnAFollower) {
    const auto r = test::deviceRegistry();
    std::string twice = withForm(test::threeGears(), "reduced");
    twice.replace(twice.find("</GearTrain>"), 12,
                  "  <Mesh driver=\"motor_angle\" driven=\"thumb_angle\"/>\n</GearTrain>");
    const std::string message =
        test::inputErrorOf([&] { Model m(readModelString(twice, r, "g.xml"), r); });
    EXPECT_NE(message.find("coordinate 'thumb_angle' is driven by two meshes"), std::string::npos)
        << message;
    // a ring of meshes: no gear is independent
    std::string ring = withForm(test::threeGears(), "reduced");
    ring.replace(ring.find("</GearTrain>"), 12,
                 "  <Mesh driver=\"thumb_angle\" driven=\"motor_angle\"/>\n</GearTrain>");
    const std::string loop =
        test::inputErrorOf([&] { Model m(readModelString(ring, r, "g.xml"), r); });
    EXPECT_NE(loop.find("GearTrain 'gears': form=\"reduced\": the meshes driving"),
              std::string::npos)
        << loop;
    EXPECT_NE(loop.find("form a loop"), std::string::npos) << loop;
    const std::string motor = withForm(test::threeGears("<Motor name=\"motor\" "
                                                        "coordinate=\"index_angle\"/>\n"),
                                       "reduced");
    try {
        Model m(readModelString(motor, r), r);
        FAIL() << "a motor on a follower's coordinate was built";
    } catch (const std::logic_error& e) {
        EXPECT_NE(std::string(e.what()).find("'motor' acts on coordinate 'index_angle', which "
                                             "follows 'motor_angle'"),
                  std::string::npos)
            << e.what();
    }
}

TEST(GearTrain, AFollowersCoordinateOutputsFollowTheDriver) {
    // index_angle = -motor_angle and thumb_angle = +motor_angle, value and speed, through the
    // outputs a Report records (COORDINATE.value, COORDINATE.speed)
    const auto r = test::deviceRegistry();
    Model m(readModelString(withForm(test::threeGears(), "reduced"), r), r);
    SimTK::State s = m.initialState();
    s.updQ()[m.built().qIndex(s, "motor_angle")] = 0.3;
    s.updU()[m.built().uIndex(s, "motor_angle")] = -1.2;
    m.system().realize(s, SimTK::Stage::Velocity);
    auto read = [&](const std::string& path) {
        double x;
        bindOutput(m, path, {}, "", "").calc(s, &x);
        return x;
    };
    EXPECT_EQ(read("index_angle.value"), -0.3);
    EXPECT_EQ(read("index_angle.speed"), 1.2);
    EXPECT_EQ(read("thumb_angle.value"), 0.3);
    EXPECT_EQ(read("thumb_angle.speed"), -1.2);
    // and a follower body's pose is the marker's geometry
    double p[4];  // a quaternion: w, x, y, z
    bindOutput(m, "index_part.orientation", {}, "", "").calc(s, p);
    EXPECT_NEAR(p[0], std::cos(-0.15), 1e-15);
}
