// The paper's study end to end, shortened: the table's columns, the prescribed motion, the load
// sharing balance and the summary.

#include <gtest/gtest.h>

#include <cmath>

#include "StudyTestUtil.h"
#include "handexo/studies/HybridStudy.h"
#include "handexo/studies/StudySettings.h"

using namespace handexo;

namespace {
// the passive study over its first 0.3 s (closing)
StudyRun shortPassiveRun(const std::string& file = "paper_passive.xml") {
    const auto r = test::allTypes();
    ModelSpec spec = readModelFile(std::string(HANDEXO_MODELS_DIR) + "/studies/" + file, r);
    setAttribute(r, *spec.upd("study"), "duration", "0.3");
    Model model(spec, r);
    return HybridStudy(model).run(model.initialState());
}
}  // namespace

TEST(HybridStudy, WritesTheDocumentedColumns) {
    const StudyRun run = shortPassiveRun();
    for (const char* column :
         {"time", "mcp_flexion", "mcp_flexion_speed", "motor_angle", "motor_speed",
          "desired_motor_angle", "motor_torque", "ring_force_x", "ring_force_y", "ring_force_z",
          "id_torque_mcp_flexion", "residual_mcp_flexion", "activation_FDS", "force_FDI_ulnar",
          "fmax_EDC", "moment_arm_FDP_pip_flexion", "load_sharing_status",
          "load_sharing_iterations"})
        EXPECT_GE(run.table.find(column), 0) << column;
    EXPECT_EQ(run.table.rowCount(), 301u);
    for (const char* key : {"peak_ring_force_z", "peak_motor_angle_deg", "peak_motor_torque",
                            "mean_activation_flexors", "mean_activation_extensors", "oscillating",
                            "oscillation_index", "load_sharing_failures", "wall_time_s"})
        EXPECT_TRUE(run.summary.contains(key)) << key;
    EXPECT_EQ(run.summary["parameters"]["controller"], "PassiveController");
}

TEST(HybridStudy, PrescribedCoordinateFollowsTheRaisedCosineExactly) {
    const StudyRun run = shortPassiveRun();
    const auto& t = run.table.column("time");
    const auto& q = run.table.column("mcp_flexion");
    const auto& u = run.table.column("mcp_flexion_speed");
    const double A = 25 * M_PI / 180, w = 2 * M_PI / 1.5;
    for (std::size_t i = 0; i < t.size(); i += 37) {
        EXPECT_NEAR(q[i], A / 2 * (1 - std::cos(w * t[i])), 1e-12) << t[i];
        EXPECT_NEAR(u[i], A / 2 * w * std::sin(w * t[i]), 1e-12) << t[i];
    }
}

TEST(HybridStudy, MusclesBalanceTheIdTorquesAndTheFingerDrivesTheExoskeleton) {
    const StudyRun run = shortPassiveRun();
    const Table& T = run.table;
    const std::size_t last = T.rowCount() - 1;
    // closing: the finger pushes the ring into flexion, the motor follows with a positive angle
    EXPECT_GT(T.column("ring_force_z")[last], 0.1);
    EXPECT_GT(T.column("motor_angle")[last], 0.01);
    EXPECT_LT(T.column("motor_angle")[last], T.column("mcp_flexion")[last]);
    EXPECT_GT(T.column("id_torque_mcp_flexion")[last], 0);
    EXPECT_EQ(run.summary["load_sharing_failures"], 0);
    // C = tau - R f: the solved forces' moments plus the residual are the ID torque, row by row
    const char* muscles[] = {"EDC", "EI", "FDS", "FDP", "FDI_radial", "FDI_ulnar"};
    for (std::size_t r = 10; r <= last; r += 50) {
        double moment = 0;
        for (const char* m : muscles)
            moment += T.column(std::string("moment_arm_") + m + "_mcp_flexion")[r] *
                      T.column(std::string("force_") + m)[r];
        EXPECT_NEAR(T.column("id_torque_mcp_flexion")[r] - moment,
                    T.column("residual_mcp_flexion")[r], 1e-9);
    }
}

TEST(HybridStudy, ReducedGearTrainRunsAsTheConstrainedOne) {
    // the shipped exoskeleton's gears are one mobility (form="reduced"); the same study with the
    // gears as two constraint equations must give the same ring force and motor angle
    const auto r = test::allTypes();
    std::vector<Table> tables;
    for (const char* form : {"reduced", "linear"}) {
        ModelSpec spec =
            readModelFile(std::string(HANDEXO_MODELS_DIR) + "/studies/paper_passive.xml", r);
        setAttribute(r, *spec.upd("study"), "duration", "0.3");
        setAttribute(r, *spec.upd("study"), "accuracy", "1e-6");
        setAttribute(r, *spec.upd("gears"), "form", form);
        Model model(spec, r);
        tables.push_back(HybridStudy(model).run(model.initialState()).table);
    }
    ASSERT_EQ(tables[0].rowCount(), tables[1].rowCount());
    for (const char* column :
         {"motor_angle", "motor_speed", "ring_force_z", "ring_force_x", "id_torque_mcp_flexion"}) {
        const auto& a = tables[0].column(column);
        const auto& b = tables[1].column(column);
        double scale = 0, difference = 0;
        for (std::size_t i = 0; i < a.size(); ++i) {
            scale = std::max(scale, std::abs(b[i]));
            difference = std::max(difference, std::abs(a[i] - b[i]));
        }
        EXPECT_LT(difference, 1e-4 * scale) << column;
        EXPECT_GT(scale, 0) << column;
    }
}

TEST(HybridStudy, NeedsItsParts) {
    const auto r = test::allTypes();
    Model model(readModelFile(std::string(HANDEXO_MODELS_DIR) + "/hand_exo.xml", r), r);
    try {
        HybridStudy study(model);
        FAIL() << "expected InputError";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("a study needs exactly one <Study> element"),
                  std::string::npos)
            << e.what();
    }
}
