// handexo process [SESSION.xml] [--device FILE] [--emg FILE] --out DIR [--column ROLE=NAME ...]
//     [--emg-channels LIST] [--position-unit U] [--extension-at min|max] [--set ELEMENT.ATTR=V]

#include <filesystem>
#include <iostream>
#include <map>

#include "Commands.h"
#include "SessionPaths.h"
#include "handexo/base/Registry.h"
#include "handexo/signal/SessionOutput.h"

namespace handexo::cli {

namespace {

// --column ROLE=NAME: the Session attribute each role sets
const std::map<std::string, std::string>& columnRoles() {
    static const std::map<std::string, std::string> roles{
        {"time", "time_column"},       {"motor_position", "position_column"},
        {"force_x", "force_x_column"}, {"force_y", "force_y_column"},
        {"force_z", "force_z_column"}, {"emg_time", "emg_time_column"}};
    return roles;
}

void set(ModelSpec& spec, const std::string& element, const std::string& attribute,
         const std::string& value) {
    ComponentSpec* target = signal::findSessionElement(spec, element);
    if (!target) {
        const std::string guess = closestName(element, {"session", "processing"});
        throw InputError("--set: no session element '" + element + "' (session, processing)" +
                         (guess.empty() ? "" : "; did you mean '" + guess + "'?"));
    }
    setAttribute(signal::sessionRegistry(), *target, attribute, value);
}

}  // namespace

void addProcessCommand(CLI::App& app) {
    auto* cmd = app.add_subcommand(
        "process", "process a recorded session (paper section 3.1): cycles, means, figures");
    struct Options {
        std::string session, device, emg, out = "results/session", positionUnit, extensionAt,
                                          emgChannels;
        std::vector<std::string> columns, settings;
        bool quiet = false;
    };
    auto o = std::make_shared<Options>();
    cmd->add_option("SESSION", o->session,
                    "session file (.xml); default: the shipped session, unless --device is given");
    cmd->add_option("--device", o->device,
                    "device file: time, motor position, force (.csv .sto .mat)");
    cmd->add_option("--emg", o->emg, "EMG file: time and one column per muscle");
    cmd->add_option("--out", o->out,
                    "output folder (cycles.csv, cycles.sto, signals.csv, session_summary.json, "
                    "figures)")
        ->capture_default_str();
    cmd->add_option("--column", o->columns,
                    "column name of a signal: ROLE=NAME, ROLE one of time, motor_position, "
                    "force_x, force_y, force_z, emg_time");
    cmd->add_option("--emg-channels", o->emgChannels,
                    "EMG channels, space-separated NAME or NAME=COLUMN (default: all columns)");
    cmd->add_option("--position-unit", o->positionUnit, "rad, deg or ticks");
    cmd->add_option("--extension-at", o->extensionAt,
                    "full extension at the motor position's min (default) or max");
    cmd->add_option(
        "--set", o->settings,
        "change a session setting: session.ATTRIBUTE=VALUE or processing.ATTRIBUTE=VALUE");
    cmd->add_flag("--quiet", o->quiet, "no messages on success");
    cmd->callback([o] {
        const bool useDefault = o->session.empty() && o->device.empty();
        ModelSpec spec =
            useDefault || !o->session.empty()
                ? signal::readSessionSpec(useDefault ? defaultSessionFile() : o->session)
                : signal::defaultSessionSpec();
        if (!o->device.empty()) set(spec, "session", "device", o->device);
        if (!o->emg.empty()) set(spec, "session", "emg", o->emg);
        for (const auto& c : o->columns) {
            const auto eq = c.find('=');
            const auto role = columnRoles().find(c.substr(0, eq));
            if (eq == std::string::npos || role == columnRoles().end())
                throw InputError("--column '" + c +
                                 "': expected ROLE=NAME with ROLE one of time, motor_position, "
                                 "force_x, force_y, force_z, emg_time");
            set(spec, "session", role->second, c.substr(eq + 1));
        }
        if (!o->emgChannels.empty()) set(spec, "session", "emg_channels", o->emgChannels);
        if (!o->positionUnit.empty()) set(spec, "session", "position_unit", o->positionUnit);
        if (!o->extensionAt.empty()) set(spec, "session", "extension_at", o->extensionAt);
        for (const auto& s : o->settings) {
            const auto eq = s.find('='), dot = s.find('.');
            if (eq == std::string::npos || dot == std::string::npos || dot > eq)
                throw InputError("--set '" + s + "': expected ELEMENT.ATTRIBUTE=VALUE");
            set(spec, s.substr(0, dot), s.substr(dot + 1, eq - dot - 1), s.substr(eq + 1));
        }
        // files given on the command line are relative to the current folder
        signal::SessionSettings settings = signal::sessionSettings(spec);
        if (!o->device.empty() || !o->emg.empty()) {
            if (!o->device.empty())
                settings.session.device = std::filesystem::absolute(o->device).string();
            if (!o->emg.empty()) settings.session.emg = std::filesystem::absolute(o->emg).string();
        }
        const signal::DeviceData device = signal::readDeviceData(settings);
        const signal::EmgData emg = signal::readEmgData(settings);
        const signal::ProcessedSession session = signal::processSession(device, emg, settings);
        std::vector<std::string> warnings;
        signal::writeProcessedSession(session, o->out, warnings);
        for (const auto& w : warnings) std::cerr << "warning: " << w << '\n';
        if (!o->quiet) {
            const auto& j = session.summary;
            std::cerr << "cycles kept " << j["cycles"]["kept"] << ", rejected "
                      << j["cycles"]["rejected"] << "; mean duration "
                      << j["mean_cycle_duration_s"].get<double>() << " s; range of motion "
                      << j["range_of_motion_deg"].get<double>() << " deg; peak flexion force "
                      << j["peak_flexion_force_N"].get<double>() << " N, extension "
                      << j["peak_extension_force_N"].get<double>() << " N\n";
            std::cerr << "wrote " << o->out
                      << "/cycles.csv, cycles.sto, signals.csv, session_summary.json, figures\n";
        }
    });
}

}  // namespace handexo::cli
