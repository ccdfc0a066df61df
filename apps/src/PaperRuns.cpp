#include "PaperRuns.h"

#include <algorithm>

#include "Commands.h"
#include "Progress.h"

namespace handexo::cli {

SweepPlan planWith(const std::string& file, const std::vector<std::string>& settings) {
    SweepPlan plan = readSweepFile(file, registry());
    for (const auto& text : settings) {
        const SweepSetting s = parseSweepSetting(text, "--set");
        for (auto& c : plan.cases) c.settings.push_back(s);
        if (std::find(plan.parameters.begin(), plan.parameters.end(), s.parameter()) ==
            plan.parameters.end())
            plan.parameters.push_back(s.parameter());
    }
    return plan;
}

SweepReport runWithBar(const SweepPlan& plan, const std::string& dir, int jobs, bool quiet,
                       const std::string& label, double maxWallTime, bool states) {
    const ParametricStudy study(plan, registry());
    SweepOptions options;
    options.jobs = jobs;
    options.maxWallTime = maxWallTime;
    options.writeStates = states;
    ProgressBar bar(label, quiet);
    options.progress = [&](const SweepProgress& p) {
        bar.update(p.total ? double(p.done) / p.total : 1.0,
                   std::to_string(p.done) + "/" + std::to_string(p.total) + " cases, " +
                       std::to_string(p.failed) + " failed");
    };
    return study.run(dir, options);
}

}  // namespace handexo::cli
