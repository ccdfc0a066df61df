// handexo calibrate STUDY.xml --session SESSION.xml|DIR --fit P1,P2,... --out DIR [--jobs N]
// handexo calibrate STUDY.xml --target KEY=VALUE,... --fit P1,P2,... --out DIR [--jobs N]
// Fits study parameters to a recorded session (studies/Calibration.h) or to numbers of the run's
// summary (studies/TargetFit.h: the paper's passive targets).

#include <filesystem>
#include <iostream>
#include <sstream>

#include "Commands.h"
#include "handexo/base/XmlModel.h"
#include "handexo/studies/Calibration.h"
#include "handexo/studies/TargetFit.h"

namespace handexo::cli {

void addCalibrateCommand(CLI::App& app) {
    auto* cmd = app.add_subcommand(
        "calibrate",
        "fit study parameters to a recorded session's cycle-mean curves, or to summary targets");
    struct Options {
        std::string study, session, target, fit, out, signals, motion;
        std::vector<std::string> settings;
        int jobs = 1, cycles = 3, maxIterations = 30;
        double sdFloor = 0.1, accuracy = 1e-7;
        bool keepRange = false, quiet = false;
    };
    auto o = std::make_shared<Options>();
    cmd->add_option("STUDY", o->study, "study file (.xml)")->required();
    auto* session = cmd->add_option(
        "--session", o->session,
        "a session file (as handexo process reads it) or a folder handexo process wrote");
    auto* target = cmd->add_option(
        "--target", o->target,
        "instead of a session: numbers of the run's summary.json to reach, comma-separated "
        "KEY=VALUE (e.g. peak_ring_force_z=1.442,peak_motor_angle_deg=13.78, the paper's passive "
        "targets)");
    session->excludes(target);
    target->excludes(session);
    cmd->add_option("--fit", o->fit,
                    "parameters to fit, comma-separated: COMPONENT.ATTRIBUTE[.x|.y|.z][:lo..hi] "
                    "(range default: the attribute's bounds)")
        ->required();
    cmd->add_option("--out", o->out,
                    "output folder (calibration.xml, calibration.json, report.md, figure)")
        ->required();
    cmd->add_option("--jobs", o->jobs, "threads for the runs")->capture_default_str();
    cmd->add_option("--set", o->settings,
                    "change a study attribute first: COMPONENT.ATTRIBUTE=VALUE");
    cmd->add_option("--signals", o->signals,
                    "signals to fit, comma-separated (default: every one both have: motor_angle, "
                    "motor_speed, force_x, force_y, force_z)");
    cmd->add_option("--motion", o->motion,
                    "the PrescribedCoordinate the session's cycles drive (default: the first "
                    "raised cosine)");
    cmd->add_flag("--keep-range", o->keepRange,
                  "do not fit the motion's amplitude (the MCP range)");
    cmd->add_option("--cycles", o->cycles, "simulated cycles per run (>= 3)")
        ->check(CLI::Range(3, 50))
        ->capture_default_str();
    cmd->add_option("--sd-floor", o->sdFloor, "weights use max(SD, this x the signal's mean SD)")
        ->check(CLI::Range(1e-6, 10.0))
        ->capture_default_str();
    cmd->add_option("--accuracy", o->accuracy,
                    "integrator accuracy of the runs (0: the study's); finite differences need "
                    "runs smooth in their parameters")
        ->check(CLI::Range(0.0, 1e-2))
        ->capture_default_str();
    cmd->add_option("--max-iterations", o->maxIterations, "solver iterations")
        ->check(CLI::Range(1, 1000))
        ->capture_default_str();
    cmd->add_flag("--quiet", o->quiet, "no messages on success");
    cmd->callback([o] {
        ModelSpec study = readModelFile(o->study, registry());
        applySettings(study, o->settings);
        if (o->session.empty() && o->target.empty())
            throw InputError(
                "calibrate: give --session (fit to a recorded session) or --target "
                "(fit to numbers of the run's summary)");
        if (!o->target.empty()) {
            TargetFitSettings settings;
            settings.parameters = parseStudyParameters(o->fit, registry(), study, "--fit");
            settings.targets = parseSummaryTargets(o->target, "--target");
            settings.accuracy = o->accuracy;
            settings.jobs = o->jobs;
            settings.solver.maxIterations = o->maxIterations;
            settings.solver.outputFile = o->out + "/ipopt.log";
            const TargetFitResult result = fitSummaryTargets(study, o->study, settings, registry());
            writeTargetFit(result, o->study, o->out);
            if (!o->quiet) {
                for (std::size_t i = 0; i < result.parameters.size(); ++i)
                    std::cerr << result.parameters[i].name() << " = " << result.values[i] << '\n';
                for (std::size_t i = 0; i < result.targets.size(); ++i)
                    std::cerr << result.targets[i].key << ": " << result.atFit[i] << " (target "
                              << result.targets[i].value << ")\n";
                std::cerr << result.fit.status
                          << (result.reached() ? "" : "; NOT every target reached") << "; "
                          << result.runs << " runs in " << result.wallSeconds << " s\nwrote "
                          << o->out << "/calibration.xml, target_fit.json, report.md\n";
            }
            if (!result.reached())
                std::cerr << "warning: not every target is reached within 0.1 % (report.md)\n";
            return;
        }
        CalibrationSettings settings;
        settings.parameters = parseStudyParameters(o->fit, registry(), study, "--fit");
        std::stringstream signals(o->signals);
        for (std::string s; std::getline(signals, s, ',');)
            if (!s.empty()) settings.signals.push_back(s);
        settings.motion = o->motion;
        settings.fitRange = !o->keepRange;
        settings.cycles = o->cycles;
        settings.sdFloor = o->sdFloor;
        settings.accuracy = o->accuracy;
        settings.jobs = o->jobs;
        settings.solver.maxIterations = o->maxIterations;
        const signal::SessionCurves session = signal::readSessionCurves(o->session);
        settings.solver.outputFile = o->out + "/ipopt.log";
        const CalibrationResult result = calibrate(study, o->study, session, settings, registry());
        std::vector<std::string> warnings;
        writeCalibration(result, registry(), o->out, warnings);
        for (const auto& w : warnings) std::cerr << "warning: " << w << '\n';
        if (!o->quiet) {
            for (std::size_t i = 0; i < result.parameters.size(); ++i)
                std::cerr << result.parameters[i].name() << " = " << result.values[i] << " +- "
                          << result.fit.statistics.standardErrors[i] << '\n';
            std::cerr << result.fit.status << "; " << result.runs << " runs in "
                      << result.wallSeconds << " s\nwrote " << o->out
                      << "/calibration.xml, calibration.json, report.md, calibration.png\n";
        }
    });
}

}  // namespace handexo::cli
