#include <Simbody.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "ViewerTestUtil.h"
#include "handexo/viewer/RunReplay.h"

using namespace handexo;
namespace fs = std::filesystem;

TEST(RunReplay, ReplaysEveryFrameOfTheRunFolder) {
    const RunSource source(test::passiveRun().dir, test::viewerRegistry());
    ASSERT_TRUE(source.isRun());
    const ViewerModelInfo info = calcViewerModelInfo(source.model(), source.timeseries());
    const ViewerRun run = replayRun(source, info, "p");
    ASSERT_EQ(run.time.size(), 401u);
    EXPECT_EQ(run.bodyPoses.size(), 401u * info.bodies.size() * 7);
    EXPECT_EQ(run.drivenCoordinate, "mcp_flexion");
    // the groups as the summary makes them: flexors pull the MCP into flexion
    for (const auto& m : info.muscles)
        EXPECT_EQ(m.group, m.name.rfind("E", 0) == 0 ? "extensor" : "flexor") << m.name;
    // the motor gear turns on the base about the pin's axis (-y of the base) by the motor angle
    // the run recorded
    auto rotation = [&](int frame, const std::string& body) {
        const int b =
            int(std::find(info.bodies.begin(), info.bodies.end(), body) - info.bodies.begin());
        const double* q = &run.bodyPoses[7 * (frame * info.bodies.size() + b) + 3];
        return SimTK::Rotation(SimTK::Quaternion(q[3], q[0], q[1], q[2]));
    };
    for (int k : {100, 400}) {
        const SimTK::Rotation relative = ~rotation(k, "exo_base") * rotation(k, "motor_gear");
        const SimTK::Rotation expected(run.motorAngleDeg[k] * M_PI / 180,
                                       SimTK::UnitVec3(0, -1, 0));
        EXPECT_LT(std::abs(run.motorAngleDeg[k]), 30);
        EXPECT_GT(std::abs(run.motorAngleDeg[k]), 0.1);
        EXPECT_TRUE(relative.isSameRotationToWithinAngle(expected, 1e-9)) << "frame " << k;
    }
}

TEST(RunReplay, AFolderWithoutStatesSaysSo) {
    const fs::path dir = fs::temp_directory_path() / "handexo_viewer_tests" / "no_states";
    fs::remove_all(dir);
    fs::create_directories(dir);
    test::writeTempFile("handexo_viewer_tests/no_states", "timeseries.csv", "time\n0\n");
    const std::string message =
        test::inputErrorOf([&] { RunSource(dir.string(), test::viewerRegistry()); });
    EXPECT_NE(message.find("model.xml: missing"), std::string::npos) << message;
    EXPECT_NE(test::inputErrorOf([] {
                  RunSource("/nonexistent/run", test::viewerRegistry());
              }).find("no such run folder or model file"),
              std::string::npos);
}

TEST(RunReplay, StatesAndTimeseriesMustAgree) {
    const fs::path dir = fs::temp_directory_path() / "handexo_viewer_tests" / "disagree";
    fs::remove_all(dir);
    fs::create_directories(dir);
    for (const char* f : {"model.xml", "states.csv"})
        fs::copy_file(fs::path(test::passiveRun().dir) / f, dir / f);
    test::writeTempFile("handexo_viewer_tests/disagree", "timeseries.csv",
                        "time,mcp_flexion\n0,0\n");
    const RunSource source(dir.string(), test::viewerRegistry());
    const std::string message = test::inputErrorOf(
        [&] { replayRun(source, calcViewerModelInfo(source.model(), source.timeseries()), "x"); });
    EXPECT_NE(message.find("timeseries.csv has 1 frames and states.csv 401"), std::string::npos)
        << message;
}
