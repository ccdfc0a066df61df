#include "handexo/signal/SessionComparison.h"

#include <algorithm>
#include <cmath>

#include "handexo/base/Diagnostics.h"
#include "handexo/signal/Cycles.h"
#include "handexo/signal/Peaks.h"

namespace handexo::signal {

namespace {

const std::vector<double>& need(const Table& t, const std::string& column,
                                const std::string& file) {
    if (t.find(column) < 0)
        throw InputError(SourceLocation{file, 1}, "", "", "no column '" + column + "'");
    return t.column(column);
}

}  // namespace

SessionComparison compareSession(const Table& simulation, const std::string& simulationFile,
                                 const Table& cycles, const std::string& cyclesFile) {
    const auto& t = need(simulation, "time", simulationFile);
    const auto& rawAngle = need(simulation, "motor_angle", simulationFile);
    if (t.size() < 3)
        throw InputError(SourceLocation{simulationFile, 0}, "", "", "has fewer than 3 rows");
    const auto& phase = need(cycles, "phase", cyclesFile);
    const int points = static_cast<int>(phase.size());
    for (const char* n : {"motor_angle", "force_x", "force_y", "force_z"}) {
        need(cycles, std::string(n) + "_mean", cyclesFile);
        need(cycles, std::string(n) + "_std", cyclesFile);
    }
    if (points < 2)
        throw InputError(SourceLocation{cyclesFile, 0}, "", "",
                         "has " + std::to_string(points) + " rows; expected a normalised cycle");

    // the simulated angle from full extension, flexion positive
    std::vector<double> angle(rawAngle.size());
    for (std::size_t i = 0; i < angle.size(); ++i)
        angle[i] = (rawAngle[i] - rawAngle.front()) * 180 / M_PI;
    const auto [lo, hi] = std::minmax_element(angle.begin(), angle.end());
    const double sign = std::abs(*hi) >= std::abs(*lo) ? 1.0 : -1.0;
    for (auto& a : angle) a *= sign;
    const double range = std::max(std::abs(*lo), std::abs(*hi));

    // the simulation's cycles: from its start through each full extension to its end
    const double dt = (t.back() - t.front()) / (t.size() - 1);
    std::vector<double> minus(angle.size());
    for (std::size_t i = 0; i < angle.size(); ++i) minus[i] = -angle[i];
    std::vector<std::size_t> bounds{0};
    for (std::size_t p : findPeaks(minus, 0.5 / dt, 0.5 * range))
        if (p > bounds.back() + 2 && p + 2 < angle.size()) bounds.push_back(p);
    bounds.push_back(angle.size() - 1);

    struct Signal {
        std::string name, simColumn;
        double simScale;
    };
    const std::vector<Signal> signals{{"motor_angle", "motor_angle", 1.0},
                                      {"force_x", "ring_force_x", 1.0},
                                      {"force_y", "ring_force_y", 1.0},
                                      {"force_z", "ring_force_z", 1.0}};
    SessionComparison out;
    std::vector<std::string> columns{"phase"};
    std::vector<std::vector<double>> data{phase};
    nlohmann::json& j = out.summary;
    j["simulation"] = simulationFile;
    j["session_cycles"] = cyclesFile;
    j["simulated_cycles"] = bounds.size() - 1;
    j["simulated_angle_sign"] = sign;
    out.figure = Figure("compare", "Simulation (dashed) over the measured cycle mean (+-1 SD)",
                        "compare.csv");
    for (const auto& s : signals) {
        const std::vector<double> x =
            s.name == "motor_angle" ? angle : need(simulation, s.simColumn, simulationFile);
        std::vector<std::vector<double>> simCycles;
        for (std::size_t k = 0; k + 1 < bounds.size(); ++k)
            simCycles.push_back(normaliseCycle(t, x, bounds[k], bounds[k + 1], points));
        const std::vector<double> sim = cycleStatistics(simCycles).mean;
        const auto& mean = need(cycles, s.name + "_mean", cyclesFile);
        const auto& std = need(cycles, s.name + "_std", cyclesFile);
        double ss = 0;
        int inside = 0;
        for (int i = 0; i < points; ++i) {
            ss += (sim[i] - mean[i]) * (sim[i] - mean[i]);
            if (std::abs(sim[i] - mean[i]) <= std[i]) ++inside;
        }
        const double simMax = *std::max_element(sim.begin(), sim.end()),
                     simMin = *std::min_element(sim.begin(), sim.end()),
                     mMax = *std::max_element(mean.begin(), mean.end()),
                     mMin = *std::min_element(mean.begin(), mean.end());
        j["signals"][s.name] = {{"rms_difference", std::sqrt(ss / points)},
                                {"simulated_peak", simMax},
                                {"measured_peak", mMax},
                                {"peak_difference", simMax - mMax},
                                {"simulated_trough", simMin},
                                {"measured_trough", mMin},
                                {"trough_difference", simMin - mMin},
                                {"simulated_range", simMax - simMin},
                                {"measured_range", mMax - mMin},
                                {"within_one_sd_fraction", double(inside) / points}};
        columns.insert(columns.end(), {"sim_" + s.name, s.name + "_mean", s.name + "_std"});
        data.push_back(sim);
        data.push_back(mean);
        data.push_back(std);
        const std::string unit =
            s.name == "motor_angle" ? "motor angle (deg)" : "force " + s.name.substr(6) + " (N)";
        out.figure.panels.push_back({unit,
                                     s.name + "_mean",
                                     s.name + "_std",
                                     "measured mean",
                                     {{"sim_" + s.name, "simulated"}}});
    }
    j["units"] = {{"motor_angle", "deg"}, {"force", "N"}};
    out.table = Table(columns);
    out.table.name = "handexo comparison";
    out.table.inDegrees = true;
    for (int i = 0; i < points; ++i) {
        std::vector<double> row;
        for (const auto& d : data) row.push_back(d[i]);
        out.table.appendRow(row);
    }
    return out;
}

}  // namespace handexo::signal
