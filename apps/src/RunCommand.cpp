// handexo run STUDY.xml --out DIR [--set component.attribute=value ...] [--view] [--quiet]

#include <iostream>
#include <nlohmann/json.hpp>

#include "Commands.h"
#include "Progress.h"
#include "handexo/base/XmlModel.h"
#include "handexo/core/Model.h"
#include "handexo/studies/HybridStudy.h"
#include "handexo/studies/RunFiles.h"
#include "handexo/studies/StudySettings.h"
#include "handexo/studies/SweepPlan.h"
#include "handexo/viewer/ViewerPage.h"

namespace handexo::cli {

std::vector<SweepSetting> applySettings(ModelSpec& spec, const std::vector<std::string>& settings) {
    std::vector<SweepSetting> applied;
    for (const auto& text : settings) {
        const std::string what = "--set '" + text + "'";
        applied.push_back(parseSweepSetting(text, what));
        applySweepSetting(registry(), spec, applied.back(), what);
    }
    return applied;
}

void addRunCommand(CLI::App& app) {
    auto* cmd = app.add_subcommand("run", "run a hybrid ID/FD study and write its results");
    struct Options {
        std::string study, out;
        std::vector<std::string> settings;
        bool quiet = false, view = false;
        double maxWallTime = -1;
    };
    auto o = std::make_shared<Options>();
    cmd->add_option("STUDY", o->study, "study file (.xml)")->required();
    cmd->add_option("--out", o->out,
                    "output folder (timeseries.csv, timeseries.sto, summary.json, states.csv, "
                    "model.xml)")
        ->required();
    cmd->add_option("--set", o->settings, "change an attribute: COMPONENT.ATTRIBUTE=VALUE");
    cmd->add_flag("--view", o->view, "also DIR/view.html, the run in 3D (as handexo view DIR)");
    cmd->add_flag("--quiet", o->quiet, "no progress bar");
    cmd->add_option("--max-wall-time", o->maxWallTime,
                    "stop the run (status timeout, exit code 3) after this many seconds")
        ->check(CLI::NonNegativeNumber);
    cmd->callback([o] {
        if (o->view) requireViewerTemplate();  // what to install, before the run
        ModelSpec spec = readModelFile(o->study, registry());
        applySettings(spec, o->settings);
        setMaxWallTime(spec, o->maxWallTime);
        Model model(std::move(spec), registry());
        HybridStudy study(model);
        ProgressBar bar("run", o->quiet);
        const StudyRun run = study.run(model.initialState(), [&](double f) { bar.update(f); });
        RunFileOptions files;
        files.states = true;
        files.modelXml = runModelXml(model.spec(), registry());
        writeRunFiles(run, o->out, files);
        for (const auto& w : run.summary.value("warnings", nlohmann::json::array()))
            std::cerr << "handexo: warning: " << w.get<std::string>() << '\n';
        if (!o->quiet)
            std::cerr << "wrote " << o->out
                      << "/timeseries.csv, timeseries.sto, summary.json, states.csv, model.xml\n";
        if (o->view) {
            writeViewFor({o->out}, {}, defaultViewPath(o->out));
            if (!o->quiet) std::cerr << "wrote " << defaultViewPath(o->out) << "\n";
        }
        if (run.summary.value("status", "ok") != "ok")
            throw RunStopped(run.summary.value("message", "") + " (the files hold the run up to " +
                             "then)");
    });
}

}  // namespace handexo::cli
