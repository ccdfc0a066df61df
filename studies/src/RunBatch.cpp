#include "handexo/studies/RunBatch.h"

#include <Simbody.h>

#include <algorithm>
#include <atomic>
#include <map>
#include <mutex>
#include <set>
#include <thread>

#include "StudyEdits.h"
#include "handexo/base/Registry.h"
#include "handexo/core/Model.h"

namespace handexo {

namespace {

// the columns of `table` named in `keep` (and time), in the table's order
Table keepColumns(const Table& table, const std::vector<std::string>& keep) {
    std::vector<int> index;
    std::vector<std::string> names;
    for (std::size_t c = 0; c < table.columnCount(); ++c) {
        const std::string& n = table.columns()[c];
        if (n == "time" || std::find(keep.begin(), keep.end(), n) != keep.end()) {
            index.push_back(int(c));
            names.push_back(n);
        }
    }
    Table out(names);
    out.name = table.name;
    out.inDegrees = table.inDegrees;
    out.reserve(table.rowCount());
    std::vector<double> row(index.size());
    for (std::size_t r = 0; r < table.rowCount(); ++r) {
        for (std::size_t k = 0; k < index.size(); ++k) row[k] = table.at(r, index[k]);
        out.appendRow(row);
    }
    return out;
}

}  // namespace

struct RunBatch::Impl {
    ModelSpec study;
    const Registry registry;
    RunBatchOptions options;
    int jobs = 1;
    std::map<std::string, EditTarget> targets;  // by COMPONENT.ATTRIBUTE
    // per worker: built models by the text of their rebuilding edits
    mutable std::vector<std::map<std::string, std::shared_ptr<const Model>>> models;
    mutable std::atomic<int> runs{0};

    Impl(ModelSpec s, const Registry& r, RunBatchOptions o)
        : study(std::move(s)), registry(r), options(std::move(o)) {
        jobs = options.jobs > 0 ? options.jobs
                                : int(std::max(1u, std::thread::hardware_concurrency()));
        models.resize(jobs);
    }

    // (the edit was applied to a copy of the study first, so its names exist)
    EditTarget classify(const SweepSetting& s) {
        const std::string key = s.component + "." + withoutDegrees(s.attribute);
        if (const auto it = targets.find(key); it != targets.end()) return it->second;
        return targets[key] = classifyEdit(registry, study, s);
    }
    EditTarget targetOf(const SweepSetting& s) const {
        return targets.at(s.component + "." + withoutDegrees(s.attribute));
    }

    // one run on worker `worker`'s models; throws on failure
    StudyRun runCase(const std::vector<SweepSetting>& settings, const ModelSpec& edited,
                     int worker) const {
        std::string key;
        ModelSpec rebuilt = study;
        for (const auto& s : settings)
            if (targetOf(s) == EditTarget::Rebuild) {
                key += s.text() + "\n";
                applySweepSetting(registry, rebuilt, s, "setting " + s.text());
            }
        auto& cache = models[worker];
        auto it = cache.find(key);
        if (it == cache.end()) {
            if (cache.size() >= 8) cache.clear();  // finite differences make many; keep a few
            it = cache.emplace(key, std::make_shared<const Model>(std::move(rebuilt), registry))
                     .first;
        }
        const std::shared_ptr<const Model> model = it->second;
        SimTK::State state = model->initialState();
        applyStateEdits(
            *model, edited, settings, [&](const SweepSetting& s) { return targetOf(s); }, state);
        const HybridStudy hybrid(*model, edited);
        StudyRun run = hybrid.run(state);
        if (!options.columns.empty()) run.table = keepColumns(run.table, options.columns);
        return run;
    }
};

RunBatch::RunBatch(ModelSpec study, const Registry& registry, RunBatchOptions options)
    : m_impl(std::make_unique<Impl>(std::move(study), registry, std::move(options))) {}

RunBatch::~RunBatch() = default;

const ModelSpec& RunBatch::study() const {
    return m_impl->study;
}

const Registry& RunBatch::registry() const {
    return m_impl->registry;
}

int RunBatch::jobs() const {
    return m_impl->jobs;
}

int RunBatch::runsUsed() const {
    return m_impl->runs;
}

std::vector<RunOutcome> RunBatch::run(const std::vector<std::vector<SweepSetting>>& cases) const {
    Impl& m = *m_impl;
    // every edit checked (and classified) before anything runs
    std::vector<ModelSpec> edited;
    edited.reserve(cases.size());
    for (const auto& settings : cases) {
        ModelSpec spec = m.study;
        for (const auto& s : settings) {
            applySweepSetting(m.registry, spec, s, "setting " + s.text());
            m.classify(s);
        }
        edited.push_back(std::move(spec));
    }
    std::vector<RunOutcome> out(cases.size());
    std::atomic<std::size_t> next{0};
    auto worker = [&](int id) {
        for (std::size_t k = next++; k < cases.size(); k = next++) {
            try {
                out[k].run = m.runCase(cases[k], edited[k], id);
                // a run the watchdog stopped (unstable, timeout) has a summary of part of the
                // run: never a result to optimise on
                const nlohmann::json& summary = out[k].run.summary;
                const std::string status = summary.value("status", "ok");
                out[k].ok = status == "ok";
                if (!out[k].ok) out[k].error = status + ": " + summary.value("message", "");
            } catch (const std::exception& e) {
                out[k].error = e.what();
            }
            ++m.runs;
        }
    };
    const int jobs = std::max(1, std::min<int>(m.jobs, int(cases.size())));
    if (jobs == 1) {
        worker(0);
    } else {
        std::vector<std::thread> pool;
        for (int j = 0; j < jobs; ++j) pool.emplace_back(worker, j);
        for (auto& t : pool) t.join();
    }
    return out;
}

}  // namespace handexo
