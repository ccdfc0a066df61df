// handexo paper --out DIR [--jobs N] [--set COMPONENT.ATTRIBUTE=VALUE ...] [--quiet]
// The paper's section 3.2 in one command: the sweep models/studies/paper.xml, its table, the
// comparison with the paper's numbers and Figs. 7-11. Rerunning it reuses the finished cases.

#include <chrono>
#include <filesystem>
#include <iostream>

#include "Commands.h"
#include "PaperFigures.h"
#include "Progress.h"
#include "SessionPaths.h"
#include "handexo/core/AtomicFile.h"
#include "handexo/core/Diagnostics.h"
#include "handexo/studies/PaperReport.h"
#include "handexo/studies/ParametricStudy.h"

namespace handexo::cli {

void addPaperCommand(CLI::App& app) {
    auto* cmd = app.add_subcommand(
        "paper", "the paper's section 3.2: its cases, figures 7-11 and the comparison");
    struct Options {
        std::string out, sweep;
        std::vector<std::string> settings;
        int jobs = 0;
        bool quiet = false;
    };
    auto o = std::make_shared<Options>();
    cmd->add_option("--out", o->out,
                    "output folder (paper_summary.csv, paper_comparison.md, figures/, cases/)")
        ->required();
    cmd->add_option("--jobs", o->jobs, "worker threads (default: the machine's cores)");
    cmd->add_option("--set", o->settings,
                    "change an attribute in every case: COMPONENT.ATTRIBUTE=VALUE");
    cmd->add_option("--sweep", o->sweep, "the paper sweep file (default: models/studies/paper.xml)");
    cmd->add_flag("--quiet", o->quiet, "no progress bar");
    cmd->callback([o] {
        const auto start = std::chrono::steady_clock::now();
        const std::string file =
            o->sweep.empty() ? modelsDir() + "/studies/paper.xml" : o->sweep;
        SweepPlan plan = readSweepFile(file, registry());
        for (const auto& text : o->settings) {
            const SweepSetting s = parseSweepSetting(text, "--set");
            for (auto& c : plan.cases) c.settings.push_back(s);
            if (std::find(plan.parameters.begin(), plan.parameters.end(), s.parameter()) ==
                plan.parameters.end())
                plan.parameters.push_back(s.parameter());
        }
        const ParametricStudy study(plan, registry());
        SweepOptions options;
        options.jobs = o->jobs;
        ProgressBar bar("paper", o->quiet);
        options.progress = [&](const SweepProgress& p) {
            bar.update(p.total ? double(p.done) / p.total : 1.0,
                       std::to_string(p.done) + "/" + std::to_string(p.total) + " cases");
        };
        const SweepReport report = study.run(o->out, options);
        if (report.progress.failed > 0)
            throw InputError(std::to_string(report.progress.failed) +
                             " paper case(s) failed; see " + o->out + "/summary.csv");
        const std::vector<PaperCase> cases = readPaperCases(plan, o->out);
        writePaperSummary(cases, o->out + "/paper_summary.csv");
        const std::vector<PaperClaim> claims = comparePaper(cases);
        const std::string markdown = paperComparisonMarkdown(claims);
        writeFileAtomically(o->out + "/paper_comparison.md", markdown);
        const auto problems = drawPaperFigures(o->out);
        for (const auto& p : problems) std::cerr << "handexo paper: " << p << '\n';
        const double seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        if (!o->quiet) {
            int agree = 0;
            for (const auto& c : claims) agree += c.agrees;
            std::cerr << "\npaper: " << cases.size() << " cases (" << report.progress.skipped
                      << " reused) in " << seconds << " s; " << agree << " of " << claims.size()
                      << " of the paper's statements agree (" << o->out
                      << "/paper_comparison.md); figures in " << o->out << "/figures\n";
        }
    });
}

}  // namespace handexo::cli
