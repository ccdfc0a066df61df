// handexo compare --sim RUN_DIR --session PROCESSED_DIR [--out DIR]: simulation vs measurement.

#include <filesystem>
#include <iomanip>
#include <iostream>

#include "Commands.h"
#include "handexo/base/AtomicFile.h"
#include "handexo/signal/SessionComparison.h"

namespace handexo::cli {

void addCompareCommand(CLI::App& app) {
    auto* cmd = app.add_subcommand(
        "compare", "lay a simulation's motor angle and ring force over a processed session");
    struct Options {
        std::string sim, session, out;
        bool quiet = false;
    };
    auto o = std::make_shared<Options>();
    cmd->add_option("--sim", o->sim, "a run folder (timeseries.csv) or a simulation .csv")
        ->required();
    cmd->add_option("--session", o->session, "a processed session folder (cycles.csv)")->required();
    cmd->add_option("--out", o->out,
                    "output folder (compare.csv, compare.json, compare figure); default: the "
                    "session folder");
    cmd->add_flag("--quiet", o->quiet, "no table on stdout");
    cmd->callback([o] {
        namespace fs = std::filesystem;
        const std::string simFile = fs::is_directory(o->sim) ? o->sim + "/timeseries.csv" : o->sim;
        const std::string cyclesFile = o->session + "/cycles.csv";
        const Table sim = readTable(simFile);
        const Table cycles = readTable(cyclesFile);
        const signal::SessionComparison c =
            signal::compareSession(sim, simFile, cycles, cyclesFile);
        const std::string out = o->out.empty() ? o->session : o->out;
        fs::create_directories(out);
        writeCsv(c.table, out + "/compare.csv");
        writeFileAtomically(out + "/compare.json", c.summary.dump(2) + "\n");
        std::string why;
        if (!signal::drawFigure(c.figure, out, why)) std::cerr << "warning: " << why << '\n';
        if (!o->quiet) {
            std::cout << std::left << std::setw(12) << "signal" << std::right << std::setw(10)
                      << "rms diff" << std::setw(10) << "sim peak" << std::setw(10) << "meas peak"
                      << std::setw(11) << "sim trough" << std::setw(12) << "meas trough"
                      << std::setw(10) << "in 1 SD" << '\n';
            for (const auto& [name, s] : c.summary["signals"].items())
                std::cout << std::left << std::setw(12) << name << std::right << std::fixed
                          << std::setprecision(3) << std::setw(10)
                          << s["rms_difference"].get<double>() << std::setw(10)
                          << s["simulated_peak"].get<double>() << std::setw(10)
                          << s["measured_peak"].get<double>() << std::setw(11)
                          << s["simulated_trough"].get<double>() << std::setw(12)
                          << s["measured_trough"].get<double>() << std::setw(9)
                          << std::setprecision(0) << 100 * s["within_one_sd_fraction"].get<double>()
                          << "%\n";
            std::cout << "(motor_angle in deg, forces in N) wrote " << out
                      << "/compare.csv, compare.json, compare.png\n";
        }
    });
}

}  // namespace handexo::cli
