// handexo synth-session --out DIR [--study STUDY.xml] [--cycles N] [--sim RUN] [--seed S] ...
// A session made from a simulation, sampled as the paper's hardware would.

#include <filesystem>
#include <iostream>

#include "Commands.h"
#include "Progress.h"
#include "SessionPaths.h"
#include "handexo/base/AtomicFile.h"
#include "handexo/base/XmlModel.h"
#include "handexo/core/Model.h"
#include "handexo/signal/Recording.h"
#include "handexo/signal/SessionSettings.h"
#include "handexo/signal/SessionSynthesis.h"
#include "handexo/studies/HybridStudy.h"

namespace handexo::cli {

namespace {

namespace fs = std::filesystem;

struct Options {
    std::string out, study, sim, motion = "mcp_motion", format = "csv", positionUnit = "ticks",
                                 emgMap;
    std::vector<std::string> settings;
    int cycles = 5, simEvery = 1;
    std::uint64_t seed = 1;
    bool quiet = false;
};

// the study with its motion repeated `cycles` times and the duration to match
Table simulate(const Options& o, nlohmann::json& info) {
    const std::string studyFile =
        o.study.empty() ? modelsDir() + "/studies/paper_passive.xml" : o.study;
    ModelSpec spec = readModelFile(studyFile, registry());
    ComponentSpec* motion = spec.upd(o.motion);
    if (!motion)
        throw InputError(SourceLocation{studyFile, 0}, "", "",
                         "no PrescribedCoordinate '" + o.motion + "' to repeat (--motion)");
    const Attribute* period = registry().get(motion->typeName()).attributes->find("period");
    if (!period) throw InputError(motion->where, motion->typeName(), motion->name, "has no period");
    const double T = period->numbers(*motion)[0];
    setAttribute(registry(), *motion, "cycles", std::to_string(o.cycles));
    ComponentSpec* study = nullptr;
    for (std::size_t i = 0; i < spec.size(); ++i)
        if (spec.at(i).typeName() == "Study") study = &spec.upd(i);
    if (!study) throw InputError(SourceLocation{studyFile, 0}, "", "", "no <Study> element");
    char duration[32];
    std::snprintf(duration, sizeof duration, "%.15g", T * o.cycles);
    setAttribute(registry(), *study, "duration", duration);
    for (const auto& s : o.settings) {
        const auto eq = s.find('='), dot = s.find('.');
        if (eq == std::string::npos || dot == std::string::npos || dot > eq)
            throw InputError("--set '" + s + "': expected COMPONENT.ATTRIBUTE=VALUE");
        ComponentSpec* target = spec.upd(s.substr(0, dot));
        if (!target) throw InputError("--set '" + s + "': the study has no such component");
        setAttribute(registry(), *target, s.substr(dot + 1, eq - dot - 1), s.substr(eq + 1));
    }
    Model model(std::move(spec), registry());
    HybridStudy hybrid(model);
    ProgressBar bar("simulate", o.quiet);
    StudyRun run = hybrid.run(model.initialState(), [&](double f) { bar.update(f); });
    info["study"] = studyFile;
    info["cycles"] = o.cycles;
    info["period_s"] = T;
    info["study_edits"] = o.settings;
    return std::move(run.table);
}

// the columns a comparison needs, every `every`th row
Table simulationExtract(const Table& run, int every) {
    std::vector<std::string> columns;
    for (const auto& c : run.columns())
        if (c == "time" || c == "mcp_flexion" || c == "mcp_flexion_speed" || c == "motor_angle" ||
            c == "motor_speed" || c.rfind("ring_force_", 0) == 0 || c.rfind("activation_", 0) == 0)
            columns.push_back(c);
    Table out(columns);
    out.name = "handexo simulation";
    for (std::size_t r = 0; r < run.rowCount(); r += every) {
        std::vector<double> row;
        for (const auto& c : columns) row.push_back(run.at(r, run.find(c)));
        out.appendRow(row);
    }
    return out;
}

void writeAs(const Table& t, const std::string& path, const std::string& format) {
    if (format == "csv") writeCsv(t, path);
    if (format == "sto") writeSto(t, path);
    if (format == "mat") signal::writeMat(t, path);
}

}  // namespace

void addSynthSessionCommand(CLI::App& app) {
    auto* cmd = app.add_subcommand(
        "synth-session",
        "make a recorded session from a simulation, sampled as the paper's hardware would");
    auto o = std::make_shared<Options>();
    cmd->add_option("--out", o->out,
                    "output folder (device, emg, session.xml, synthesis.json, simulation.csv)")
        ->required();
    cmd->add_option("--study", o->study,
                    "study to run (default: models/studies/paper_passive.xml)");
    cmd->add_option("--cycles", o->cycles, "closing-opening cycles to simulate")
        ->check(CLI::Range(1, 1000))
        ->capture_default_str();
    cmd->add_option("--motion", o->motion, "the PrescribedCoordinate whose cycles are repeated")
        ->capture_default_str();
    cmd->add_option("--sim", o->sim,
                    "sample an existing run instead (RUN_DIR with timeseries.csv, or a .csv)");
    cmd->add_option("--seed", o->seed, "random seed")->capture_default_str();
    cmd->add_option("--format", o->format, "file format of device and EMG files")
        ->check(CLI::IsMember({"csv", "sto", "mat"}))
        ->capture_default_str();
    cmd->add_option("--position-unit", o->positionUnit, "ticks (raw encoder) or rad")
        ->check(CLI::IsMember({"ticks", "rad"}))
        ->capture_default_str();
    cmd->add_option("--emg-map", o->emgMap,
                    "EMG channels from muscles, e.g. 'FDI=FDI_radial+FDI_ulnar EI=EI FDS=FDS "
                    "EDC=EDC' (the default)");
    cmd->add_option("--sim-every", o->simEvery, "keep every Nth row in simulation.csv")
        ->check(CLI::Range(1, 1000))
        ->capture_default_str();
    cmd->add_option("--set", o->settings, "change a study attribute: COMPONENT.ATTRIBUTE=VALUE");
    cmd->add_flag("--quiet", o->quiet, "no progress bar or messages");
    cmd->callback([o] {
        signal::SynthesisSettings s;
        s.seed = o->seed;
        s.position_unit = o->positionUnit;
        if (!o->emgMap.empty()) s.channels = signal::parseChannelMap(o->emgMap);
        nlohmann::json info;
        Table run;
        std::string simFile;
        if (!o->sim.empty()) {
            simFile = fs::is_directory(o->sim) ? o->sim + "/timeseries.csv" : o->sim;
            run = readTable(simFile);
            info["simulation_run"] = simFile;
        } else {
            run = simulate(*o, info);
            simFile = "simulation.csv";
        }
        signal::SynthesizedSession session = signal::synthesizeSession(run, simFile, s);
        session.info["generated_by"] = info;
        const Table extract = simulationExtract(run, o->simEvery);

        // the session file that reads these files
        ModelSpec spec = signal::defaultSessionSpec();
        auto& sessionSpec = static_cast<signal::SessionSpec&>(spec.upd(0));
        sessionSpec.device = "device." + o->format;
        sessionSpec.emg = "emg." + o->format;
        sessionSpec.position_unit = o->positionUnit;
        std::string channels;
        for (const auto& [c, m] : s.channels) channels += (channels.empty() ? "" : " ") + c;
        sessionSpec.emg_channels = channels;
        std::string xml = writeModelXml(spec, signal::sessionRegistry());
        const auto afterDeclaration = xml.find("?>") + 2;
        xml.insert(afterDeclaration,
                   "\n<!-- A session synthesized by handexo synth-session (seed " +
                       std::to_string(o->seed) +
                       ", see synthesis.json) from simulation.csv. Process it with\n"
                       "       handexo process session.xml --out DIR -->");

        fs::create_directories(o->out);
        writeAs(session.device, o->out + "/device." + o->format, o->format);
        writeAs(session.emg, o->out + "/emg." + o->format, o->format);
        writeCsv(extract, o->out + "/simulation.csv");
        writeFileAtomically(o->out + "/synthesis.json", session.info.dump(2) + "\n");
        writeFileAtomically(o->out + "/session.xml", xml);
        if (!o->quiet)
            std::cerr << "wrote " << o->out << "/device." << o->format << ", emg." << o->format
                      << ", session.xml, synthesis.json, simulation.csv\n";
    });
}

}  // namespace handexo::cli
