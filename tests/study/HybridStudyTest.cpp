// The paper's study end to end, shortened: the table's columns, the prescribed motion, the load
// sharing balance and the summary.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "TestSupport.h"
#include "handexo/base/Registry.h"
#include "handexo/base/XmlModel.h"
#include "handexo/core/Model.h"
#include "handexo/muscles/DeGrooteCurves.h"
#include "handexo/muscles/DeGrooteMuscle.h"
#include "handexo/muscles/HillMuscle.h"
#include "handexo/study/FrameAnalysis.h"
#include "handexo/study/HybridStudy.h"
#include "handexo/study/StudyEdit.h"
#include "handexo/study/StudySettings.h"
#include "handexo/types/AllTypes.h"

using namespace handexo;

namespace {
// the passive study over its first 0.3 s (closing)
StudyRun shortPassiveRun(const std::string& file = "paper_passive.xml") {
    const auto r = allTypes();
    ModelSpec spec = readModelFile(std::string(HANDEXO_MODELS_DIR) + "/studies/" + file, r);
    setAttribute(r, *spec.upd("study"), "duration", "0.3");
    Model model(spec, r);
    return HybridStudy(model).run(model.initialState());
}

// `spec` with every HillMuscle a DeGrooteMuscle of the same parameters and path, in place
ModelSpec withDeGrooteMuscles(const ModelSpec& spec) {
    ModelSpec out;
    for (std::size_t i = 0; i < spec.size(); ++i) {
        const auto* hill = dynamic_cast<const HillMuscleSpec*>(&spec.at(i));
        if (!hill) {
            out.add(spec.at(i).clone());
            continue;
        }
        DeGrooteMuscleSpec d;
        d.name = hill->name;
        d.where = hill->where;
        d.max_isometric_force = hill->max_isometric_force;
        d.optimal_fiber_length = hill->optimal_fiber_length;
        d.tendon_slack_length = hill->tendon_slack_length;
        d.pennation_angle = hill->pennation_angle;
        d.max_contraction_velocity = hill->max_contraction_velocity;
        d.path_points = hill->path_points;
        d.path_wraps = hill->path_wraps;
        out.add(std::move(d));
    }
    out.sourceFile = spec.sourceFile;
    return out;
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
    EXPECT_EQ(run.summary["parameters"]["controller"]["type"], "PassiveController");
    EXPECT_EQ(run.summary["parameters"]["motor"]["damping"], 0.1066);
    EXPECT_EQ(run.summary["parameters"]["study"]["duration"], 0.3);
    for (const char* stage : {"advance_s", "inverse_dynamics_s", "muscle_state_s", "analyses_s",
                              "record_s", "integrator_steps", "realizations"})
        EXPECT_TRUE(run.summary["timing"].contains(stage)) << stage;
    for (const char* analysis : {"load_sharing_s", "load_sharing_feedback_s", "run_summary_s"})
        EXPECT_TRUE(run.summary["timing"]["analyses"].contains(analysis)) << analysis;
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

TEST(HybridStudy, MinimumJerkMotionReachesTheAmplitudeAndStopsAtRest) {
    const auto r = allTypes();
    ModelSpec spec =
        readModelFile(std::string(HANDEXO_MODELS_DIR) + "/studies/paper_passive.xml", r);
    setAttribute(r, *spec.upd("mcp_motion"), "shape", "minimum_jerk");
    Model model(spec, r);
    const StudyRun run = HybridStudy(model).run(model.initialState());
    const auto& t = run.table.column("time");
    const auto& q = run.table.column("mcp_flexion");
    const auto& u = run.table.column("mcp_flexion_speed");
    const double A = 25 * M_PI / 180, h = 0.75;
    for (std::size_t i = 0; i < t.size(); i += 23) {
        // the closing's quintic, mirrored for the opening
        const double s = (t[i] <= h ? t[i] : 1.5 - t[i]) / h;
        EXPECT_NEAR(q[i], A * s * s * s * (10 - 15 * s + 6 * s * s), 1e-12) << t[i];
        EXPECT_NEAR(std::abs(u[i]), A * 30 * s * s * (1 - s) * (1 - s) / h, 1e-12) << t[i];
    }
    EXPECT_NEAR(*std::max_element(q.begin(), q.end()), A, 1e-12);
    EXPECT_NEAR(q.back(), 0, 1e-12);
    EXPECT_NEAR(u.back(), 0, 1e-12);
    // the finger moved the exoskeleton
    EXPECT_GT(run.summary["peak_motor_angle_deg"].get<double>(), 1);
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

TEST(HybridStudy, PassiveStudyRunsWithDeGrooteMuscles) {
    // the paper's passive study with all six muscles as De Groote muscles: the same paths and
    // rigid tendons, so the same moment arms; only f_max (the active force-length and
    // force-velocity curves) differs, and with it the activations
    const auto r = allTypes();
    ModelSpec thelen =
        readModelFile(std::string(HANDEXO_MODELS_DIR) + "/studies/paper_passive.xml", r);
    setAttribute(r, *thelen.upd("study"), "duration", "0.3");
    const ModelSpec degroote = withDeGrooteMuscles(thelen);
    Model hillModel(thelen, r), dgModel(degroote, r);
    ASSERT_EQ(dgModel.componentsOf<DeGrooteMuscle>().size(), 6u);
    ASSERT_TRUE(dgModel.componentsOf<HillMuscle>().empty());
    const StudyRun th = HybridStudy(hillModel).run(hillModel.initialState());
    const StudyRun dg = HybridStudy(dgModel).run(dgModel.initialState());
    EXPECT_EQ(dg.summary["load_sharing_failures"], 0);
    const Table &A = th.table, &B = dg.table;
    ASSERT_EQ(A.rowCount(), B.rowCount());
    const SimTK::State& s0 = dgModel.initialState();
    double largest = 0;
    for (const HillMuscle* hill : hillModel.componentsOf<HillMuscle>()) {
        const std::string m = hill->name();
        const auto& h = hill->spec();
        // frame 0 is at rest: f_max = F0 fL cos(alpha) in both, so the ratio is that of fL
        const double L = hill->bindPath(hillModel).calcLength(hillModel.initialState());
        EXPECT_EQ(L, dgModel.findComponentAs<Muscle>(m)->bindPath(dgModel).calcLength(s0));
        const double l = hill->calcFiberState(L, 0).normalizedFiberLength;
        EXPECT_NEAR(B.column("fmax_" + m)[0] / A.column("fmax_" + m)[0],
                    degroote::calcActiveForceLength(l) / calcActiveForceLength(l, h), 1e-9)
            << m;
        for (std::size_t k = 0; k < B.rowCount(); ++k) {
            const double a = B.column("activation_" + m)[k];
            ASSERT_TRUE(a >= 0 && a <= 1) << m << " " << k;
            largest = std::max(largest, std::abs(a - A.column("activation_" + m)[k]));
            // each run's force is its activation times its own f_max
            EXPECT_NEAR(B.column("force_" + m)[k], a * B.column("fmax_" + m)[k], 1e-9);
        }
        // the moment arms are the model's, whatever the curves
        EXPECT_EQ(B.column("moment_arm_" + m + "_mcp_flexion")[150],
                  A.column("moment_arm_" + m + "_mcp_flexion")[150]);
    }
    EXPECT_GT(largest, 1e-4);  // the curves differ, and so do the activations
}

TEST(HybridStudy, ReducedGearTrainRunsAsTheConstrainedOne) {
    // the shipped exoskeleton's gears are one mobility (form="reduced"); the same study with the
    // gears as two constraint equations must give the same ring force and motor angle
    const auto r = allTypes();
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
    const auto r = allTypes();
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

namespace {
// an analysis element of a plugin's, with a check of its own settings
struct CheckedSpec : SpecOf<CheckedSpec> {
    static constexpr const char* kTypeName = "CheckedAnalysis";
    double limit = 1;
};
class CheckedAnalysis : public SettingOf<CheckedSpec>, public AnalysisElement {
public:
    using SettingOf::SettingOf;
    void validate(Diagnostics& diagnostics) const override {
        if (spec().limit < 0) error(diagnostics, "limit must be >= 0");
    }
    std::vector<std::unique_ptr<FrameAnalysis>> makeAnalyses(const ComponentSpec&) const override {
        return {};
    }
};
}  // namespace

TEST(HybridStudy, EverySettingsElementOfAnEditedCopyValidatesItself) {
    Registry r = allTypes();
    auto table = AttributeTable::forRecord<CheckedSpec>();
    table->real("limit", &CheckedSpec::limit);
    r.add<CheckedSpec, CheckedAnalysis>("a test analysis", table);
    const std::string study = std::string(HANDEXO_MODELS_DIR) + "/studies/paper_passive.xml";
    const ModelSpec spec = readModelString(
        test::modelXml("<include file=\"" + study + "\"/>\n<CheckedAnalysis name=\"checked\"/>"), r,
        (std::filesystem::temp_directory_path() / "checked.xml").string());
    const Model model(spec, r);
    // a sweep's edits of the settings elements: the analysis's own check, load sharing's, the
    // Study's, none of which the built model saw
    for (const auto& [edit, expected] : std::vector<std::pair<StudyEdit, std::string>>{
             {{"checked", "limit", "-1"}, "limit must be >= 0"},
             {{"load_sharing", "solver", "direct"}, ""},
             {{"study", "report_interval", "0.002"}, ""}}) {
        ModelSpec edited = spec;
        applyStudyEdit(r, edited, edit, "test");
        if (edit.component == "load_sharing")
            applyStudyEdit(r, edited, {"load_sharing", "p", "3"}, "t");
        const std::string error = test::inputErrorOf([&] { HybridStudy(model, edited); });
        if (!expected.empty()) {
            EXPECT_NE(error.find(expected), std::string::npos) << error;
        }
        if (edit.component == "load_sharing") {
            EXPECT_NE(error.find("needs p = 2"), std::string::npos) << error;
        }
        if (edit.component == "study") {
            EXPECT_EQ(error, "");
        }
    }
}
