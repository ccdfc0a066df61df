#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "TestSupport.h"
#include "handexo/base/Diagnostics.h"
#include "handexo/base/Registry.h"
#include "handexo/base/XmlModel.h"
#include "handexo/core/Model.h"
#include "handexo/fit/TargetFit.h"
#include "handexo/study/HybridStudy.h"
#include "handexo/types/AllTypes.h"

namespace handexo {
namespace {

namespace fs = std::filesystem;

const std::string kPassive = std::string(HANDEXO_MODELS_DIR) + "/studies/paper_passive.xml";

// the passive study over a half-length cycle (0.75 s), to keep the fits short
ModelSpec shortPassive(const Registry& r) {
    ModelSpec study = readModelFile(kPassive, r);
    for (const StudyEdit& s :
         std::vector<StudyEdit>{{"mcp_motion", "period", "0.75"}, {"study", "duration", "0.75"}})
        applyStudyEdit(r, study, s, "test");
    return study;
}

nlohmann::json summaryWith(ModelSpec study, const std::vector<StudyEdit>& edits,
                           const Registry& r) {
    for (const auto& e : edits) applyStudyEdit(r, study, e, "test");
    Model model(study, r);
    return HybridStudy(model).run(model.initialState()).summary;
}

TEST(TargetFit, RecoversTheDampingAndRingStationThatGaveTheTargets) {
    // round trip: the summary of a run with known damping and station are the targets; the fit
    // starts from the shipped values (0.1066 N m s/rad, 0.05801 m) and must find them again
    const Registry r = allTypes();
    const ModelSpec study = shortPassive(r);
    const double damping = 0.09, station = 0.0560;
    const nlohmann::json truth =
        summaryWith(study,
                    {{"study", "accuracy", "1e-7"},
                     {"motor", "damping", "0.09"},
                     {"index_ring", "ring_location", "0.056 0.01006 -0.00598"}},
                    r);
    TargetFitSettings settings;
    settings.parameters = parseStudyParameters(
        "motor.damping:0.01..1,index_ring.ring_location.x:0.03..0.09", r, study, "--fit");
    settings.targets = {{"peak_ring_force_z", truth["peak_ring_force_z"].get<double>()},
                        {"peak_motor_angle_deg", truth["peak_motor_angle_deg"].get<double>()}};
    settings.jobs = 2;
    const TargetFitResult fit = fitSummaryTargets(study, kPassive, settings, r);
    EXPECT_TRUE(fit.reached(1e-4)) << fit.fit.status;
    EXPECT_NEAR(fit.values[0], damping, 0.01 * damping);
    EXPECT_NEAR(fit.values[1], station, 0.002 * station);
    // the start is where the study file puts it, and it misses the targets
    EXPECT_DOUBLE_EQ(fit.start[0], 0.1066);
    EXPECT_FALSE(std::abs(fit.atStart[0] / settings.targets[0].value - 1) < 1e-3);
    std::cout << fit.runs << " runs, " << fit.fit.iterations << " iterations, " << fit.wallSeconds
              << " s: damping " << fit.values[0] << ", station " << fit.values[1] << "\n";

    // the files: the overlay gives the fitted values back
    const fs::path dir = fs::temp_directory_path() / "handexo_target_fit";
    fs::remove_all(dir);
    writeTargetFit(fit, kPassive, dir.string());
    const std::string top = test::writeTempFile(
        "handexo_target_fit", "fitted.xml",
        test::modelXml("<include file=\"" + kPassive + "\"/>\n<include file=\"" +
                       (dir / "calibration.xml").string() + "\"/>"));
    const ModelSpec fitted = readModelFile(top, r);
    for (int i = 0; i < 2; ++i)
        EXPECT_DOUBLE_EQ(fit.parameters[i].valueIn(r, fitted), fit.values[i]);
    std::stringstream text;
    text << std::ifstream(dir / "target_fit.json").rdbuf();
    const auto j = nlohmann::json::parse(text.str());
    EXPECT_EQ(j["reached"], true);
    EXPECT_EQ(j["targets"].size(), 2u);
    EXPECT_TRUE(fs::exists(dir / "report.md"));
}

TEST(TargetFit, ParsesTargetsAndRejectsMalformedOnes) {
    const auto t = parseSummaryTargets("peak_ring_force_z=1.442,peak_motor_angle_deg=13.78", "x");
    ASSERT_EQ(t.size(), 2u);
    EXPECT_EQ(t[1].key, "peak_motor_angle_deg");
    EXPECT_DOUBLE_EQ(t[1].value, 13.78);
    for (const char* bad : {"peak_ring_force_z", "=1", "peak_ring_force_z=abc",
                            "peak_ring_force_z=1e999", "a=1,a=2", ""})
        EXPECT_THROW(parseSummaryTargets(bad, "--target"), InputError) << bad;
}

TEST(TargetFit, AKeyTheSummaryLacksIsTheUsersError) {
    const Registry r = allTypes();
    const ModelSpec study = shortPassive(r);
    TargetFitSettings settings;
    settings.parameters = parseStudyParameters("motor.damping", r, study, "--fit");
    settings.targets = {{"peak_ring_forse_z", 1.4}};
    settings.accuracy = 0;
    try {
        fitSummaryTargets(study, kPassive, settings, r);
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("peak_ring_forse_z"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace handexo
