// handexo tune STUDY.xml --vary P:lo..hi[:log],... --out DIR [--set P=V ...] [--jobs N]
// Controller parameters that minimise a summary key in the worst scenario, calm with a margin
// (studies/Tuning.h).

#include <iostream>

#include "Commands.h"
#include "handexo/base/XmlModel.h"
#include "handexo/studies/Tuning.h"

namespace handexo::cli {

void addTuneCommand(CLI::App& app) {
    auto* cmd = app.add_subcommand(
        "tune",
        "find controller parameters that assist the most while staying calm, with a "
        "margin, in every scenario");
    struct Options {
        std::string study, vary, out, objective = "peak_ring_force_z", controller, compare;
        std::vector<std::string> settings, scenarios, across, constraints, gains;
        int jobs = 1, grid = 5, refine = 40;
        double margin = 1.5;
        bool maximize = false, noDelayCheck = false, quiet = false;
    };
    auto o = std::make_shared<Options>();
    cmd->add_option("STUDY", o->study, "study file (.xml)")->required();
    cmd->add_option("--vary", o->vary, "the box, comma-separated: COMPONENT.ATTRIBUTE:lo..hi[:log]")
        ->required();
    cmd->add_option("--out", o->out,
                    "output folder (tune.json, tuned_study.xml, tune.md, tune_map.png)")
        ->required();
    cmd->add_option("--set", o->settings,
                    "change a study attribute in every run: COMPONENT.ATTRIBUTE=VALUE");
    cmd->add_option("--jobs", o->jobs, "threads for the runs")->capture_default_str();
    cmd->add_option("--objective", o->objective, "summary.json key to minimise")
        ->capture_default_str();
    cmd->add_flag("--maximize", o->maximize, "maximise the objective instead");
    cmd->add_option("--constraint", o->constraints,
                    "KEY=true|false, KEY<=V or KEY>=V on summary keys, in every run (default "
                    "oscillating=false)");
    cmd->add_option("--scenario", o->scenarios,
                    "a scenario: an overlay file of <set>s (e.g. from handexo calibrate's "
                    "scenarios/)");
    cmd->add_option("--across", o->across,
                    "scenarios P:v1,v2,... (P1+P2:v1,v2 sets both); several combine as a grid");
    cmd->add_option("--margin", o->margin, "gain factor that must also be calm (1: no margin)")
        ->capture_default_str();
    cmd->add_option("--gains", o->gains,
                    "the gains --margin scales (default: the controller's kp and kd)");
    cmd->add_option("--controller", o->controller,
                    "the controller component (default: the first --vary parameter's)");
    cmd->add_flag("--no-delay-check", o->noDelayCheck,
                  "skip the run with one more sample of sensor delay");
    cmd->add_option("--grid", o->grid, "grid points per parameter")
        ->check(CLI::Range(2, 50))
        ->capture_default_str();
    cmd->add_option("--refine", o->refine, "COBYLA evaluations after the grid")
        ->check(CLI::Range(0, 10000))
        ->capture_default_str();
    cmd->add_option("--compare", o->compare,
                    "a sweep file whose cases are judged alongside (e.g. "
                    "models/studies/paper.xml)");
    cmd->add_flag("--quiet", o->quiet, "no messages on success");
    cmd->callback([o] {
        ModelSpec study = readModelFile(o->study, registry());
        const std::vector<SweepSetting> fixed = applySettings(study, o->settings);
        TuneSettings s;
        s.parameters = parseStudyParameters(o->vary, registry(), study, "--vary");
        std::vector<std::vector<StudyScenario>> groups;
        std::vector<StudyScenario> files;
        for (const auto& f : o->scenarios)
            files.push_back(readScenarioFile(f, o->study, registry()));
        groups.push_back(files);
        for (const auto& a : o->across) groups.push_back(acrossScenarios(a, "--across"));
        s.scenarios = combineScenarios(groups);
        s.objective = o->objective;
        s.maximize = o->maximize;
        for (const auto& c : o->constraints)
            s.constraints.push_back(parseSummaryConstraint(c, "--constraint"));
        s.margin = o->margin;
        s.gains = o->gains;
        s.controller = o->controller;
        s.delayCheck = !o->noDelayCheck;
        s.search.gridPoints = o->grid;
        s.search.maxRefine = o->refine;
        s.jobs = o->jobs;
        if (!o->compare.empty()) s.compare = readSweepFile(o->compare, registry()).cases;
        const TuneResult result = tune(study, o->study, fixed, s, registry());
        std::vector<std::string> warnings;
        writeTune(result, o->out, warnings);
        for (const auto& w : warnings) std::cerr << "warning: " << w << '\n';
        if (!o->quiet) {
            if (result.best < 0) {
                std::cerr << "no calm point in the box\n";
            } else {
                const auto& b = result.evaluations[result.best];
                for (std::size_t i = 0; i < b.x.size(); ++i)
                    std::cerr << result.settings.parameters[i].name() << " = " << b.x[i] << '\n';
                std::cerr << "worst-case " << result.settings.objective << " " << b.objective
                          << "; calm with gains x " << result.gainMarginFound << '\n';
            }
            std::cerr << result.runs << " runs in " << result.wallSeconds << " s\nwrote " << o->out
                      << "/tune.json, tuned_study.xml, tune.md, tune_map.png\n";
        }
    });
}

}  // namespace handexo::cli
