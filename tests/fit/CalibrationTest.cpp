#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "TestSupport.h"
#include "handexo/base/Registry.h"
#include "handexo/base/XmlModel.h"
#include "handexo/core/Model.h"
#include "handexo/fit/Calibration.h"
#include "handexo/fit/SimulationColumns.h"
#include "handexo/signal/SessionSynthesis.h"
#include "handexo/study/HybridStudy.h"
#include "handexo/types/AllTypes.h"

namespace handexo {
namespace {

namespace fs = std::filesystem;

const std::string kPassive = std::string(HANDEXO_MODELS_DIR) + "/studies/paper_passive.xml";

std::string readText(const fs::path& p) {
    std::stringstream s;
    s << std::ifstream(p).rdbuf();
    return s.str();
}

// A session recorded from `study` with `edits` as the hardware would (synthesizeSession: 155 Hz
// with jitter, encoder ticks, force noise and bias), written to `dir` and processed.
signal::SessionCurves recordSession(const ModelSpec& study, const std::vector<StudyEdit>& edits,
                                    const Registry& r, const fs::path& dir) {
    ModelSpec spec = study;
    for (const auto& e : edits) applyStudyEdit(r, spec, e, "test");
    Model model(spec, r);
    const StudyRun run = HybridStudy(model).run(model.initialState());
    signal::SynthesisSettings s;
    s.simulation = runSimulationColumns();
    s.seed = 11;
    s.channels.clear();
    const signal::SynthesizedSession session = signal::synthesizeSession(run.table, "run", s);
    fs::create_directories(dir);
    writeCsv(session.device, (dir / "device.csv").string());
    std::ofstream(dir / "session.xml") << test::modelXml(
        "<Session name=\"session\" device=\"device.csv\" position_unit=\"ticks\"/>");
    return signal::readSessionCurves((dir / "session.xml").string());
}

TEST(Calibration, RecoversTheMotorDampingRingStationAndMcpRangeOfASession) {
    // the session: the passive study with other damping, ring station and MCP range, five
    // cycles of 1 s (shorter than the paper's 1.5 s, to keep the test short), three processed
    const Registry r = allTypes();
    const ModelSpec study = readModelFile(kPassive, r);
    const fs::path dir = fs::temp_directory_path() / "handexo_calibration_recovers";
    fs::remove_all(dir);
    const double damping = 0.085, station = 0.0555, range = 21;
    const signal::SessionCurves session =
        recordSession(study,
                      {{"motor", "damping", "0.085"},
                       {"index_ring", "ring_location", "0.0555 0.01006 -0.00598"},
                       {"mcp_motion", "amplitude_deg", "21"},
                       {"mcp_motion", "period", "1"},
                       {"mcp_motion", "cycles", "5"},
                       {"study", "duration", "5"}},
                      r, dir / "session");
    ASSERT_EQ(session.cycles, 3);
    EXPECT_NEAR(session.cycleDuration, 1.0, 0.01);

    // from the shipped values (0.1066, 0.05801 m, 25 deg)
    CalibrationSettings settings;
    settings.parameters =
        parseStudyParameters("motor.damping,index_ring.ring_location.x", r, study, "--fit");
    settings.jobs = 2;
    const CalibrationResult result = calibrate(study, kPassive, session, settings, r);
    ASSERT_EQ(result.parameters.size(), 3u);
    EXPECT_EQ(result.parameters[2].name(), "mcp_motion.amplitude_deg");
    const double truth[] = {damping, station, range};
    for (int i = 0; i < 3; ++i) {
        const double se = result.fit.statistics.standardErrors[i];
        const double error = std::abs(result.values[i] - truth[i]);
        EXPECT_TRUE(error <= 0.05 * truth[i] || error <= 2 * se)
            << result.parameters[i].name() << " = " << result.values[i] << " +- " << se
            << ", truth " << truth[i];
        std::cout << result.parameters[i].name() << ": fitted " << result.values[i] << " +- " << se
                  << ", truth " << truth[i] << " (" << 100 * error / truth[i] << " %)\n";
    }
    EXPECT_TRUE(result.fit.converged) << result.fit.status;
    EXPECT_LT(result.fit.cost, 0.1 * result.fit.startCost);
    std::cout << result.runs << " runs, " << result.fit.iterations << " iterations, "
              << result.wallSeconds << " s\n";

    // the files: the overlay includes into the study and gives the fitted values
    std::vector<std::string> warnings;
    writeCalibration(result, r, (dir / "out").string(), warnings);
    const std::string top = test::writeTempFile(
        "handexo_calibration_recovers", "calibrated.xml",
        test::modelXml("<include file=\"" + kPassive + "\"/>\n<include file=\"" +
                       (dir / "out" / "calibration.xml").string() + "\"/>"));
    const ModelSpec calibrated = readModelFile(top, r);
    for (int i = 0; i < 3; ++i)
        EXPECT_DOUBLE_EQ(result.parameters[i].valueIn(r, calibrated), result.values[i]);
    EXPECT_DOUBLE_EQ(result.parameters[0].valueIn(r, calibrated), result.values[0]);
    const auto j = nlohmann::json::parse(readText(dir / "out" / "calibration.json"));
    EXPECT_DOUBLE_EQ(j["parameters"]["motor.damping"]["value"].get<double>(), result.values[0]);
    EXPECT_GT(j["parameters"]["motor.damping"]["standard_error"].get<double>(), 0);
    EXPECT_EQ(j["correlation"]["matrix"].size(), 3u);
    EXPECT_GT(j["signals"]["force_z"]["r_squared"].get<double>(), 0.99);
    EXPECT_EQ(j["runs"].get<int>(), result.runs);
    EXPECT_TRUE(fs::exists(dir / "out" / "report.md"));
    EXPECT_TRUE(fs::exists(dir / "out" / "scenarios" / "motor.damping+2se.xml"));
}

TEST(Calibration, ReportsTwoParametersTheSessionCannotTellApart) {
    // a second damper on the motor's coordinate acts as the motor's own damping does: only the
    // sum of the two shows in any session
    const Registry r = allTypes();
    const std::string file = test::writeTempFile(
        "handexo_calibration_apart", "study.xml",
        test::modelXml("<include file=\"" + kPassive + "\"/>\n" +
                       "<CoordinateSpringDamper name=\"horn\" coordinate=\"motor_angle\" "
                       "damping=\"0.03\"/>\n<set parameter=\"motor.damping\" value=\"0.074\"/>"));
    const ModelSpec study = readModelFile(file, r);
    const signal::SessionCurves session = signal::readSessionCurves(
        std::string(HANDEXO_MODELS_DIR) + "/sessions/passive_40bpm/session.xml");
    CalibrationSettings settings;
    settings.parameters = parseStudyParameters("motor.damping,horn.damping", r, study, "--fit");
    settings.fitRange = false;
    settings.jobs = 2;
    settings.solver.maxIterations = 2;
    const CalibrationResult result = calibrate(study, file, session, settings, r);
    EXPECT_GT(std::abs(result.fit.statistics.correlation(0, 1)), 0.95)
        << result.fit.statistics.correlation;
    // the sum is what the session fixes: the shipped value
    EXPECT_NEAR(result.values[0] + result.values[1], 0.1066, 0.005);
    const fs::path out = fs::temp_directory_path() / "handexo_calibration_apart" / "out";
    std::vector<std::string> warnings;
    writeCalibration(result, r, out.string(), warnings);
    const std::string report = readText(out / "report.md");
    EXPECT_NE(report.find("Warning: `motor.damping` and `horn.damping` are not identifiable from "
                          "this session"),
              std::string::npos)
        << report;
    const auto j = nlohmann::json::parse(readText(out / "calibration.json"));
    ASSERT_EQ(j["not_identifiable"].size(), 1u);
    EXPECT_EQ(j["not_identifiable"][0]["parameters"][1], "horn.damping");
}

TEST(Calibration, InputErrorsNameWhatIsWrong) {
    const Registry r = allTypes();
    const ModelSpec study = readModelFile(kPassive, r);
    signal::SessionCurves one = signal::readSessionCurves(std::string(HANDEXO_MODELS_DIR) +
                                                          "/sessions/passive_40bpm/session.xml");
    CalibrationSettings settings;
    settings.parameters = parseStudyParameters("motor.damping", r, study, "--fit");
    settings.motion = "pip_hold";
    EXPECT_NE(test::inputErrorOf([&] { calibrate(study, kPassive, one, settings, r); })
                  .find("PrescribedCoordinate 'pip_hold': the calibrated motion must have "
                        "shape=\"raised_cosine\""),
              std::string::npos);
    settings.motion = "";
    settings.signals = {"EDC"};
    EXPECT_NE(test::inputErrorOf([&] {
                  calibrate(study, kPassive, one, settings, r);
              }).find("--signals 'EDC': a simulation has motor_angle"),
              std::string::npos);
    settings.signals = {};
    for (auto& sd : one.std) std::fill(sd.begin(), sd.end(), 0.0);
    EXPECT_NE(test::inputErrorOf([&] {
                  calibrate(study, kPassive, one, settings, r);
              }).find("has no spread over its 3 cycle(s)"),
              std::string::npos);
}

}  // namespace
}  // namespace handexo
