// handexo run STUDY.xml --out DIR [--set component.attribute=value ...] [--quiet]

#include <iostream>
#include <nlohmann/json.hpp>

#include "Commands.h"
#include "Progress.h"
#include "handexo/core/Model.h"
#include "handexo/core/XmlModel.h"
#include "handexo/studies/HybridStudy.h"
#include "handexo/studies/RunFiles.h"

namespace handexo::cli {

namespace {

// --set COMPONENT.ATTRIBUTE=VALUE edits, applied to the specs before the model is built
void applySettings(ModelSpec& spec, const std::vector<std::string>& settings) {
    for (const auto& setting : settings) {
        const auto eq = setting.find('='), dot = setting.find('.');
        if (eq == std::string::npos || dot == std::string::npos || dot > eq)
            throw InputError("--set '" + setting + "': expected COMPONENT.ATTRIBUTE=VALUE");
        const std::string component = setting.substr(0, dot);
        ComponentSpec* target = spec.upd(component);
        if (!target) {
            const std::string guess = closestName(component, spec.names());
            throw InputError("--set '" + setting + "': the study has no component '" + component +
                             "'" + (guess.empty() ? "" : "; did you mean '" + guess + "'?"));
        }
        setAttribute(registry(), *target, setting.substr(dot + 1, eq - dot - 1),
                     setting.substr(eq + 1));
    }
}

}  // namespace

void addRunCommand(CLI::App& app) {
    auto* cmd = app.add_subcommand("run", "run a hybrid ID/FD study and write its results");
    struct Options {
        std::string study, out;
        std::vector<std::string> settings;
        bool quiet = false;
    };
    auto o = std::make_shared<Options>();
    cmd->add_option("STUDY", o->study, "study file (.xml)")->required();
    cmd->add_option("--out", o->out, "output folder (timeseries.csv, timeseries.sto, summary.json)")
        ->required();
    cmd->add_option("--set", o->settings, "change an attribute: COMPONENT.ATTRIBUTE=VALUE");
    cmd->add_flag("--quiet", o->quiet, "no progress bar");
    cmd->callback([o] {
        ModelSpec spec = readModelFile(o->study, registry());
        applySettings(spec, o->settings);
        Model model(std::move(spec), registry());
        HybridStudy study(model);
        ProgressBar bar("run", o->quiet);
        const StudyRun run = study.run(model.initialState(), [&](double f) { bar.update(f); });
        writeRunFiles(run, o->out);
        if (!o->quiet)
            std::cerr << "wrote " << o->out << "/timeseries.csv, timeseries.sto, summary.json\n";
    });
}

}  // namespace handexo::cli
