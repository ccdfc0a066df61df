// handexo paper --out DIR [--jobs N] [--set COMPONENT.ATTRIBUTE=VALUE ...] [--quiet]
//               [--stability-map | --robustness]
// The paper's section 3.2 in one command: the sweep models/studies/paper.xml, its table, the
// comparison with the paper's numbers, Figs. 7-11 and the pictures of Figs. 2b and 12; the same
// cases run on past the motion's end (DIR/after_stop) give the phases of Figs. 8-9 and the peak
// force by phase. Rerunning it reuses the finished cases.

#include <chrono>
#include <filesystem>
#include <iostream>

#include "Commands.h"
#include "PaperRuns.h"
#include "SessionPaths.h"
#include "handexo/base/AtomicFile.h"
#include "handexo/base/Diagnostics.h"
#include "handexo/paper/PaperFigures.h"
#include "handexo/paper/PaperReport.h"
#include "handexo/paper/PaperSnapshots.h"
#include "handexo/paper/StabilityMap.h"
#include "handexo/studies/ParametricStudy.h"
#include "handexo/studies/StudyParameter.h"
#include "handexo/studies/SweepSummary.h"

namespace handexo::cli {

namespace {
// s: the paper's cases last as long as its motion (1.5 s, paper_passive.xml and
// paper_admittance.xml); they are run again this much longer for the phase after the stop
constexpr double kPaperDuration = 1.5, kPastStop = 0.5;

// the duration of the runs past the stop: the cases' own (a --set study.duration, else the
// paper's) and kPastStop more
std::string pastStopDuration(const std::vector<std::string>& settings) {
    double duration = kPaperDuration;
    for (const auto& text : settings) {
        const SweepSetting s = parseSweepSetting(text, "--set");
        if (s.component == "study" && s.attribute == "duration")
            duration = std::strtod(s.value.c_str(), nullptr);
    }
    return exactText(duration + kPastStop);
}
}  // namespace

template <class Options>
void runStabilityMaps(const Options& o) {
    const auto start = std::chrono::steady_clock::now();
    const std::string out = o.out + "/stability";
    std::string markdown =
        "# Stability maps of the admittance controller\n\nPeak ring force (max |F_z|) and the "
        "oscillation flag of each run over kp x m. A mass is *calm* when its run and the runs of "
        "every larger mass at that kp do not oscillate.\n\n";
    std::vector<std::pair<std::string, std::string>> boundaries;
    std::string timings;
    for (const auto& [file, title] :
         std::vector<std::pair<std::string, std::string>>{{"stability_map", "continuous"},
                                                          {"stability_map_155hz", "155 Hz"},
                                                          {"stability_map_50hz", "50 Hz"}}) {
        const SweepPlan plan = planWith(modelsDir() + "/studies/" + file + ".xml", o.settings);
        const auto t0 = std::chrono::steady_clock::now();
        runWithBar(plan, out + "/" + plan.name, o.jobs, o.quiet, title, o.maxWallTime);
        const double seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        const StabilityMap map = readStabilityMap(plan, out + "/" + plan.name);
        writeStabilityMap(map, out);
        markdown += stabilityMarkdown(map);
        boundaries.emplace_back(plan.name, title);
        timings += "- " + plan.name + ": " + std::to_string(plan.cases.size()) + " runs, " +
                   std::to_string(seconds) + " s\n";
    }
    markdown += "## Wall time of this run\n\n" + timings;
    writeFileAtomically(out + "/stability_map.md", markdown);
    for (const auto& p : drawStabilityMap(out, "stability_map", boundaries))
        std::cerr << "handexo paper: " << p << '\n';
    if (!o.quiet)
        std::cerr << "\nstability maps in "
                  << std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()
                  << " s: " << out << "/stability_map.md, stability_map.png\n";
}

void addPaperCommand(CLI::App& app) {
    auto* cmd = app.add_subcommand(
        "paper", "the paper's section 3.2: its cases, figures 2b and 7-12 and the comparison");
    struct Options {
        std::string out, sweep;
        std::vector<std::string> settings;
        int jobs = 0;
        bool quiet = false, stabilityMap = false, robustness = false;
        double maxWallTime = -1;
    };
    auto o = std::make_shared<Options>();
    cmd->add_option("--out", o->out,
                    "output folder (paper_summary.csv, paper_comparison.md, figures/ with Figs. 2b "
                    "and 7-12, cases/, after_stop/)")
        ->required();
    cmd->add_option("--jobs", o->jobs, "worker threads (default: the machine's cores)");
    cmd->add_option("--set", o->settings,
                    "change an attribute in every case: COMPONENT.ATTRIBUTE=VALUE");
    cmd->add_option("--sweep", o->sweep,
                    "the paper sweep file (default: models/studies/paper.xml)");
    cmd->add_flag("--quiet", o->quiet, "no progress bar");
    cmd->add_option("--max-wall-time", o->maxWallTime,
                    "wall-time limit of each case in seconds (status timeout)")
        ->check(CLI::NonNegativeNumber);
    cmd->add_flag("--stability-map", o->stabilityMap,
                  "instead: kp x m maps of peak force and oscillation, continuous and at 155 and "
                  "50 Hz (models/studies/stability_map*.xml), into DIR/stability");
    cmd->add_flag("--robustness", o->robustness,
                  "instead: the paper's cases under every formulation its text leaves open "
                  "(motion shape, admittance variant, sampled loop and delay, filtered force, "
                  "friction split, geometry), into DIR/robustness (robustness.md, .csv, figures)");
    cmd->callback([o] {
        if (o->stabilityMap && o->robustness)
            throw InputError("paper: --stability-map and --robustness are two different runs");
        if (o->stabilityMap) return runStabilityMaps(*o);
        if (o->robustness)
            return runPaperRobustness(o->out, o->jobs, o->quiet, o->maxWallTime, o->settings);
        const auto start = std::chrono::steady_clock::now();
        const std::string file = o->sweep.empty() ? modelsDir() + "/studies/paper.xml" : o->sweep;
        const SweepPlan plan = planWith(file, o->settings);
        // the pictures need each case's states: a case finished by an older handexo runs again
        for (const SweepCase& c : plan.cases) {
            const std::string folder = caseDir(o->out, c);
            if (std::filesystem::exists(folder + "/summary.json") &&
                !std::filesystem::exists(folder + "/states.csv"))
                std::filesystem::remove(folder + "/summary.json");
        }
        const SweepReport report =
            runWithBar(plan, o->out, o->jobs, o->quiet, "paper", o->maxWallTime, true);
        if (report.progress.failed > 0)
            throw InputError(std::to_string(report.progress.failed) +
                             " paper case(s) failed; see " + o->out + "/summary.csv");
        const std::vector<PaperCase> cases = readPaperCases(plan, o->out);
        writePaperSummary(cases, o->out + "/paper_summary.csv");
        const std::vector<PaperClaim> claims = comparePaper(cases);
        // the same cases run on past the motion's end (it stops at 1.5 s): the phases of Figs.
        // 8-9 and the peak force after the stop
        std::vector<std::string> longer = o->settings;
        longer.push_back("study.duration=" + pastStopDuration(o->settings));
        const SweepPlan pastStop = planWith(file, longer);
        const SweepReport pastReport = runWithBar(pastStop, o->out + "/after_stop", o->jobs,
                                                  o->quiet, "past the stop", o->maxWallTime);
        std::string markdown = paperComparisonMarkdown(claims);
        if (pastReport.progress.failed == 0)
            markdown +=
                "\n" + phasePeaksMarkdown(readPaperCases(pastStop, o->out + "/after_stop", true));
        writeFileAtomically(o->out + "/paper_comparison.md", markdown);
        auto problems = drawPaperFigures(o->out, "after_stop");
        for (auto& p : drawPaperSnapshots(o->out, cases, registry())) problems.push_back(p);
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
