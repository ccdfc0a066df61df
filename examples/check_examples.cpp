// Checks of the four examples' runs, each a property of its result that a wrong implementation
// would break. Usage: check_examples linear|peak|gauge|impedance RUN_FOLDER (exit 1 on a failure).

#include <cmath>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>

#include "handexo/base/Table.h"

namespace {

int failures = 0;

void expectNear(double a, double b, double tolerance, const std::string& what) {
    if (std::abs(a - b) <= tolerance) return;
    std::cerr << "check_examples: " << what << ": " << a << " != " << b << '\n';
    ++failures;
}

void expect(bool ok, const std::string& what) {
    if (ok) return;
    std::cerr << "check_examples: " << what << '\n';
    ++failures;
}

// (b) the linear muscle's force is a F0 and load sharing balances the MCP with it included
void checkLinear(const handexo::Table& t) {
    const char* muscles[] = {"EDC", "EI", "FDS", "FDP", "FDI_radial", "FDI_ulnar", "linear_flexor"};
    const auto& a = t.column("activation_linear_flexor");
    double used = 0;
    for (std::size_t r = 0; r < t.rowCount(); ++r) {
        expectNear(t.column("force_linear_flexor")[r], 20 * a[r], 1e-9, "f = a F0");
        expectNear(t.column("fmax_linear_flexor")[r], 20, 0, "fmax = F0");
        double moment = 0;
        for (const char* m : muscles)
            moment += t.column(std::string("moment_arm_") + m + "_mcp_flexion")[r] *
                      t.column(std::string("force_") + m)[r];
        expectNear(t.column("id_torque_mcp_flexion")[r] - moment,
                   t.column("residual_mcp_flexion")[r], 1e-9, "MCP balance");
        used = std::max(used, a[r]);
    }
    expect(used > 1e-3, "load sharing never activated the linear muscle");
}

// (c) the summary's peak is the column's largest value, and the thumb ring is loaded
void checkPeak(const handexo::Table& t, const nlohmann::json& summary) {
    const auto& f = t.column("thumb_ring_force_norm");
    double peak = 0;
    for (double v : f) peak = std::max(peak, v);
    expectNear(summary.at("thumb_ring_peak_force").get<double>(), peak, 1e-9 * peak, "peak key");
    expect(peak > 1e-3, "the thumb ring carried no force");
}

// (d) the gauge reads gain * force + bias of the ring it is on, every frame
void checkGauge(const handexo::Table& t) {
    const char* axes[] = {"_x", "_y", "_z"};
    const double bias[] = {0, 0, 0.05};
    double largest = 0;
    for (std::size_t r = 0; r < t.rowCount(); ++r) {
        double norm = 0;
        for (int i = 0; i < 3; ++i) {
            const double f = t.column(std::string("thumb_ring.force") + axes[i])[r];
            const double g = t.column(std::string("thumb_gauge.reading") + axes[i])[r];
            expectNear(g, 1.02 * f + bias[i], 1e-12, "reading");
            norm += g * g;
            largest = std::max(largest, std::abs(f));
        }
        expectNear(t.column("thumb_gauge.magnitude")[r], std::sqrt(norm), 1e-12, "magnitude");
    }
    expect(largest > 1e-3, "the thumb ring carried no force");
}

// (a) the command is the impedance law of the finger angle the law read, every frame
void checkImpedance(const handexo::Table& t) {
    double peak = 0;
    for (std::size_t r = 0; r < t.rowCount(); ++r) {
        const double q = t.column("mcp_flexion.value")[r];
        const double theta = t.column("motor.angle")[r], w = t.column("motor.speed")[r];
        expectNear(t.column("controller.torque")[r], 0.05 * (q - theta) - 0.002 * w, 1e-12,
                   "tau = k (q - theta) - b w");
        expectNear(t.column("controller.desired_angle")[r], q, 0, "desired angle");
        peak = std::max(peak, theta);
    }
    expect(peak > 0.05, "the motor did not follow the finger");
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 3) {
        std::cerr << "usage: check_examples linear|peak|gauge|impedance RUN_FOLDER\n";
        return 2;
    }
    const std::string kind = argv[1], dir = argv[2];
    try {
        const handexo::Table t = handexo::readTable(dir + "/timeseries.csv");
        nlohmann::json summary;
        std::ifstream(dir + "/summary.json") >> summary;
        if (kind == "linear") {
            checkLinear(t);
        } else if (kind == "peak") {
            checkPeak(t, summary);
        } else if (kind == "gauge") {
            checkGauge(t);
        } else if (kind == "impedance") {
            checkImpedance(t);
        } else {
            std::cerr << "check_examples: unknown check '" << kind << "'\n";
            return 2;
        }
    } catch (const std::exception& e) {
        std::cerr << "check_examples: " << e.what() << '\n';
        return 1;
    }
    if (failures) return 1;
    std::cout << "check_examples " << kind << ": ok\n";
    return 0;
}
