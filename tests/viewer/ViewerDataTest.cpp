// The data a page draws, against the model itself at the run's own states: body poses against
// the model's station locations, muscle points against the run's path lengths, activations
// against timeseries.csv, ring forces against what the load cell recorded.

#include <Simbody.h>
#include <gtest/gtest.h>

#include "ViewerTestUtil.h"
#include "handexo/core/SystemBuilder.h"
#include "handexo/devices/LoadCell.h"
#include "handexo/devices/RingBushing.h"
#include "handexo/muscles/HillMuscle.h"
#include "handexo/study/StateRecorder.h"
#include "handexo/viewer/ViewerData.h"

using namespace handexo;
using test::PassiveRun;
using test::passiveRun;

namespace {

// the page's data for the passive run, read back from its JSON text as the page reads it
const nlohmann::json& pageData() {
    static const nlohmann::json data = nlohmann::json::parse(
        makeViewerData({passiveRun().dir}, {}, test::viewerRegistry()).dump());
    return data;
}

// the run's own state at `frame`: q, u and t as the integrator had them (in memory, not read
// back from states.csv), on the model the run used
SimTK::State runState(int frame) {
    const PassiveRun& r = passiveRun();
    SimTK::State s = r.model->initialState();
    StateRecorder(*r.model).apply(r.run.states, frame, s);
    r.model->system().realize(s, SimTK::Stage::Velocity);
    return s;
}

int bodyIndex(const std::string& name) {
    const auto& bodies = pageData()["model"]["bodies"];
    for (std::size_t i = 0; i < bodies.size(); ++i)
        if (bodies[i] == name) return int(i);
    return -1;
}

// X_GB of body `b` at `frame` from the data: a position and a quaternion (x, y, z, w)
SimTK::Transform pose(int frame, int b) {
    const auto& poses = pageData()["runs"][0]["bodyPoses"];
    const std::size_t i = 7 * (std::size_t(frame) * pageData()["model"]["bodies"].size() + b);
    const SimTK::Quaternion q(poses[i + 6].get<double>(), poses[i + 3].get<double>(),
                              poses[i + 4].get<double>(), poses[i + 5].get<double>());
    return SimTK::Transform(SimTK::Rotation(q),
                            SimTK::Vec3(poses[i].get<double>(), poses[i + 1].get<double>(),
                                        poses[i + 2].get<double>()));
}

const std::vector<int> kFrames = {0, 1, 137, 250, 400};

}  // namespace

TEST(ViewerData, IsVersionedAndHoldsEveryFrame) {
    const nlohmann::json& d = pageData();
    EXPECT_EQ(d["format"], "handexo-view");
    EXPECT_EQ(d["version"], kViewerDataVersion);
    ASSERT_EQ(d["runs"].size(), 1u);
    EXPECT_EQ(d["runs"][0]["frames"], 401);
    EXPECT_EQ(d["runs"][0]["label"], "passive");
    EXPECT_EQ(d["model"]["bodies"].size(), 12u);
    EXPECT_EQ(d["model"]["muscles"].size(), 6u);
    EXPECT_EQ(d["model"]["rings"].size(), 2u);
}

TEST(ViewerData, BodyPosesPutEveryStationWhereTheModelHasIt) {
    const PassiveRun& r = passiveRun();
    const SystemBuilder& built = r.model->built();
    ASSERT_EQ(built.stations().size(), 2u);  // the finger tips
    for (int frame : kFrames) {
        const SimTK::State s = runState(frame);
        for (const StationInfo& station : built.stations()) {
            const int b = bodyIndex(station.body);
            ASSERT_GE(b, 0) << station.body;
            const SimTK::Vec3 exported = pose(frame, b) * station.location;
            const SimTK::Vec3 own = built.calcStationLocation(s, station.name);
            EXPECT_LT((exported - own).norm(), 1e-9) << station.name << " at frame " << frame;
        }
        // and the rings' centres, on the exoskeleton's geared followers, where each bushing has
        // its ring (the data's own ring centres too)
        const auto& centres = pageData()["runs"][0]["ringCentres"];
        int k = 0;
        for (const RingBushing* ring : r.model->componentsOf<RingBushing>()) {
            const Vec3 own = ring->bind(*r.model).ringCentreInGround(s);
            const SimTK::Vec3 exported =
                pose(frame, bodyIndex(ring->spec().ring_body)) * toVec3(ring->spec().ring_location);
            for (int i = 0; i < 3; ++i) {
                EXPECT_NEAR(exported[i], own[i], 1e-9) << ring->name() << " at frame " << frame;
                EXPECT_NEAR(centres[3 * (frame * 2 + k) + i].get<double>(), own[i], 1e-9);
            }
            ++k;
        }
    }
}

TEST(ViewerData, MusclePointsGiveTheRunsPathLengths) {
    const PassiveRun& r = passiveRun();
    const auto& points = pageData()["runs"][0]["musclePoints"];
    const auto& muscles = pageData()["model"]["muscles"];
    std::size_t total = 0;
    for (const auto& m : muscles) total += m["points"].get<std::size_t>();
    for (int frame : kFrames) {
        const SimTK::State s = runState(frame);
        std::size_t offset = 0;
        for (const auto& m : muscles) {
            const int n = m["points"];
            auto point = [&](int k) {
                const std::size_t i = 3 * (frame * total + offset + k);
                return SimTK::Vec3(points[i].get<double>(), points[i + 1].get<double>(),
                                   points[i + 2].get<double>());
            };
            double length = 0;
            for (int k = 1; k < n; ++k) length += (point(k) - point(k - 1)).norm();
            const double own = r.model->findComponentAs<HillMuscle>(m["name"].get<std::string>())
                                   ->bindPath(*r.model)
                                   .calcLength(s);
            // exact over straight segments; over a wrap's surface the drawn points lie at most
            // 5 deg apart, so their chords fall short of the arc by at most 3.2e-4 of it (the
            // hand's wrapped arcs are under 3 mm); the page's points are rounded to 0.1 nm
            EXPECT_LE(length, own + 1e-8) << m["name"] << " at frame " << frame;
            EXPECT_GT(length, own - 1e-6) << m["name"] << " at frame " << frame;
            offset += n;
        }
    }
}

TEST(ViewerData, ActivationsAndForcesAreTheTimeseriesColumns) {
    const Table series = readTable(passiveRun().dir + "/timeseries.csv");
    const auto& run = pageData()["runs"][0];
    const auto& muscles = pageData()["model"]["muscles"];
    for (std::size_t i = 0; i < muscles.size(); ++i) {
        const std::string name = muscles[i]["name"];
        const auto& a = series.column("activation_" + name);
        const auto& f = series.column("force_" + name);
        ASSERT_EQ(run["activation"][i].size(), a.size());
        for (std::size_t k = 0; k < a.size(); ++k) {
            EXPECT_EQ(run["activation"][i][k].get<double>(), a[k]) << name << " frame " << k;
            EXPECT_EQ(run["force"][i][k].get<double>(), f[k]) << name << " frame " << k;
        }
    }
    EXPECT_EQ(run["motorAngleDeg"][100].get<double>(),
              series.column("motor_angle")[100] * 180 / M_PI);
}

TEST(ViewerData, RingForcesAreWhatTheLoadCellRecorded) {
    // the replayed state (from states.csv) gives the force the run's own state gave, velocity
    // terms included: the index ring's force in ground, turned into the sensor's frame
    const PassiveRun& r = passiveRun();
    const Table series = readTable(r.dir + "/timeseries.csv");
    const LoadCell::Handle cell = r.model->findComponentAs<LoadCell>("load_cell")->bind(*r.model);
    const auto& forces = pageData()["runs"][0]["ringForces"];
    const auto& rings = pageData()["model"]["rings"];
    ASSERT_EQ(rings[0]["name"], "index_ring");
    for (int frame : kFrames) {
        const SimTK::State s = runState(frame);
        const Vec3 recorded{series.column("ring_force_x")[frame],
                            series.column("ring_force_y")[frame],
                            series.column("ring_force_z")[frame]};
        const Vec3 inGround = cell.sensorToGround(s, recorded);
        for (int i = 0; i < 3; ++i)
            EXPECT_NEAR(forces[3 * (frame * rings.size()) + i].get<double>(), inGround[i], 1e-9)
                << "frame " << frame;
    }
}

TEST(ViewerData, RunsOfAnotherModelDoNotShareAPage) {
    const std::string model = std::string(HANDEXO_MODELS_DIR) + "/pendulum.xml";
    const std::string message = test::inputErrorOf([&] {
        makeViewerData({passiveRun().dir, model}, {}, test::viewerRegistry());
    });
    EXPECT_NE(message.find("its model has other bodies"), std::string::npos) << message;
}

TEST(ViewerData, AModelFileIsDrawnAtRestInOneFrame) {
    const nlohmann::json d = makeViewerData({std::string(HANDEXO_MODELS_DIR) + "/hand_exo.xml"}, {},
                                            test::viewerRegistry());
    EXPECT_EQ(d["runs"][0]["frames"], 1);
    EXPECT_EQ(d["runs"][0]["label"], "hand_exo");
    EXPECT_TRUE(d["runs"][0]["activation"].empty());
}

TEST(ViewerData, MeshesAreEmbeddedInMetres) {
    test::writeTempFile(
        "handexo_viewer_mesh", "meshes/tet.obj",
        "v 0 0 0\nv 40 0 0\nv 0 40 0\nv 0 0 40\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n");
    const std::string model = test::writeTempFile(
        "handexo_viewer_mesh", "model.xml",
        test::modelXml(
            "<Body name=\"bob\" mass=\"1\" inertia=\"1e-3 1e-3 1e-3 0 0 0\">\n"
            "  <Geometry shape=\"mesh\" file=\"meshes/tet.obj\" scale=\"0.001 0.002 "
            "0.001\"/>\n</Body>\n"
            "<PinJoint name=\"swing\" parent=\"ground\" child=\"bob\" axis=\"0 0 1\"/>"));
    const nlohmann::json d = makeViewerData({model}, {}, test::viewerRegistry());
    const auto& mesh = d["model"]["shapes"][0]["mesh"];
    EXPECT_EQ(mesh["indices"], (std::vector<int>{0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3}));
    EXPECT_EQ(mesh["positions"],
              (std::vector<double>{0, 0, 0, 0.04, 0, 0, 0, 0.08, 0, 0, 0, 0.04}));
}
