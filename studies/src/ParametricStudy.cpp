#include "handexo/studies/ParametricStudy.h"

#include <atomic>
#include <chrono>
#include <filesystem>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <thread>

#include "StudyEdits.h"
#include "handexo/base/AtomicFile.h"
#include "handexo/base/Registry.h"
#include "handexo/base/XmlModel.h"
#include "handexo/core/Model.h"
#include "handexo/studies/HybridStudy.h"
#include "handexo/studies/RunFiles.h"
#include "handexo/studies/StudySettings.h"
#include "handexo/studies/SweepSummary.h"

namespace handexo {

struct ParametricStudy::Impl {
    SweepPlan plan;
    const Registry registry;                   // a copy: the study may outlive the caller's
    std::map<std::string, ModelSpec> studies;  // by path, read once
    std::map<std::pair<std::string, std::string>, EditTarget> targets;  // (study, parameter)

    // the built models, one per worker, study and set of rebuilding settings. Per worker: two
    // threads integrating on one Simbody 3.7 System with CPodes derail each other (the explicit
    // integrators do not), so workers share nothing but the specs.
    struct Built {
        std::once_flag once;
        std::shared_ptr<const Model> model;
        std::string error;
    };
    mutable std::mutex builtMutex;
    mutable std::map<std::string, std::unique_ptr<Built>> built;

    Impl(SweepPlan p, const Registry& r) : plan(std::move(p)), registry(r) {}

    EditTarget classify(const std::string& study, const SweepSetting& s) {
        const auto key = std::make_pair(study, s.parameter());
        if (const auto it = targets.find(key); it != targets.end()) return it->second;
        const ModelSpec& spec = studies.at(study);
        const ComponentSpec* component = spec.find(s.component);
        const SourceLocation where{plan.sourceFile, 0};
        if (!component) {
            const std::string guess = closestName(s.component, spec.names());
            throw InputError(where, "Sweep", plan.name,
                             "parameter '" + s.parameter() + "': " + study + " has no component '" +
                                 s.component + "'" +
                                 (guess.empty() ? "" : "; did you mean '" + guess + "'?"));
        }
        const ComponentType& type = registry.get(component->typeName());
        const std::string attribute = withoutDegrees(s.attribute);
        const Attribute* declared = type.attributes->find(attribute);
        if (!declared) {
            const std::string guess = closestName(attribute, type.attributes->names());
            throw InputError(where, "Sweep", plan.name,
                             "parameter '" + s.parameter() + "': " + component->typeName() +
                                 " has no attribute '" + s.attribute + "'" +
                                 (guess.empty() ? "" : "; did you mean '" + guess + "'?"));
        }
        return targets[key] = classifyEdit(registry, spec, s);
    }

    std::shared_ptr<const Model> modelFor(const SweepCase& c, int worker) const {
        std::string key = std::to_string(worker) + "\n" + c.study;
        std::vector<const SweepSetting*> rebuild;
        for (const auto& s : c.settings)
            if (targets.at({c.study, s.parameter()}) == EditTarget::Rebuild) {
                key += "\n" + s.text();
                rebuild.push_back(&s);
            }
        Built* b = nullptr;
        {
            std::lock_guard<std::mutex> lock(builtMutex);
            auto& slot = built[key];
            if (!slot) slot = std::make_unique<Built>();
            b = slot.get();
        }
        std::call_once(b->once, [&] {
            try {
                ModelSpec spec = studies.at(c.study);
                for (const SweepSetting* s : rebuild)
                    applySweepSetting(registry, spec, *s, "setting " + s->text());
                b->model = std::make_shared<const Model>(std::move(spec), registry);
            } catch (const std::exception& e) {
                b->error = e.what();
            }
        });
        if (!b->model) throw std::runtime_error(b->error);
        return b->model;
    }

    // one case, start to finish, on worker `worker`'s models; throws on failure. `xml` gets the
    // case's model file (its settings in it) when the options ask for states.
    StudyRun runCase(const SweepCase& c, int worker, const SweepOptions& options,
                     std::string& xml) const {
        ModelSpec edited = studies.at(c.study);
        for (const auto& s : c.settings) {
            try {
                applySweepSetting(registry, edited, s, "setting " + s.text());
            } catch (const InputError& e) {
                throw InputError("setting " + s.text() + ": " + e.what());
            }
        }
        setMaxWallTime(edited, options.maxWallTime);  // the command line's limit wins
        const std::shared_ptr<const Model> model = modelFor(c, worker);
        SimTK::State state = model->initialState();
        applyStateEdits(
            *model, edited, c.settings,
            [&](const SweepSetting& s) {
                return targets.at({c.study, s.parameter()});
            },
            state);
        const HybridStudy study(*model, edited);
        if (options.writeStates) xml = runModelXml(edited, registry);
        return study.run(state);
    }
};

ParametricStudy::ParametricStudy(SweepPlan plan, const Registry& registry)
    : m_impl(std::make_unique<Impl>(std::move(plan), registry)) {
    Impl& m = *m_impl;
    for (const SweepCase& c : m.plan.cases) {
        if (!m.studies.count(c.study)) m.studies.emplace(c.study, readModelFile(c.study, registry));
        for (const auto& s : c.settings) m.classify(c.study, s);
    }
}

ParametricStudy::~ParametricStudy() = default;

const SweepPlan& ParametricStudy::plan() const {
    return m_impl->plan;
}

SweepReport ParametricStudy::run(const std::string& dir, const SweepOptions& options) const {
    namespace fs = std::filesystem;
    using Clock = std::chrono::steady_clock;
    const Impl& m = *m_impl;
    const auto start = Clock::now();
    SweepReport report;
    report.cases = m.plan.shard(options.shard, options.shards);
    fs::create_directories(dir + "/cases");
    writeFileAtomically(dir + "/plan.json", m.plan.toJson().dump(2) + "\n");

    // what is left to do
    std::vector<std::size_t> todo;
    SweepProgress progress;
    progress.total = int(report.cases.size());
    for (std::size_t i : report.cases) {
        const CaseOutcome o = readCaseOutcome(dir, m.plan.cases[i]);
        using S = CaseOutcome::Status;
        // a failure or a timeout stands unless retried; an unstable run is a result
        const bool complete =
            o.status == S::Done || o.status == S::Unstable ||
            ((o.status == S::Failed || o.status == S::Timeout) && !options.retryFailed);
        if (complete) {
            ++progress.done;
            ++progress.skipped;
            if (o.status == S::Failed) ++progress.failed;
            if (o.status == S::Unstable || o.status == S::Timeout) ++progress.stopped;
        } else {
            todo.push_back(i);
        }
    }

    int jobs = options.jobs > 0 ? options.jobs : int(std::thread::hardware_concurrency());
    jobs = std::max(1, std::min<int>(jobs, int(todo.size())));
    std::mutex progressMutex;
    std::atomic<std::size_t> next{0};
    double workSeconds = 0;  // summed over the cases run here
    std::optional<IoError> firstIo;
    auto worker = [&](int id) {
        for (std::size_t k = next++; k < todo.size(); k = next++) {
            const SweepCase& c = m.plan.cases[todo[k]];
            const std::string folder = caseDir(dir, c);
            const auto caseStart = Clock::now();
            // the case's own failure is its result (failed.json); a file that cannot be written
            // is the machine's (a full disk): the case is left to run again on the next run
            bool failed = false, stopped = false;
            std::optional<IoError> io;
            try {
                fs::create_directories(folder);
                fs::remove(folder + "/summary.json");
                fs::remove(folder + "/failed.json");
                writeFileAtomically(folder + "/case.json", caseRecord(c).dump(2) + "\n");
                std::optional<StudyRun> run;
                RunFileOptions files;
                files.sto = options.writeSto;
                files.states = options.writeStates;
                try {
                    run = m.runCase(c, id, options, files.modelXml);
                } catch (const std::exception& e) {
                    failed = true;
                    writeFileAtomically(folder + "/failed.json",
                                        nlohmann::json{{"message", e.what()}}.dump(2) + "\n");
                }
                if (run) {
                    writeRunFiles(*run, folder, files);
                    stopped = run->summary.value("status", "ok") != "ok";
                }
            } catch (const IoError& e) {
                io = e;
            } catch (const fs::filesystem_error& e) {
                io = IoError(e.path1().string(), e.code().value(), e.code().message());
            }
            if (io) {
                failed = stopped = false;
                try {  // the reason, where there is room for it
                    writeFileAtomically(
                        folder + "/failed.json",
                        nlohmann::json{{"message", io->what()}, {"io", true}}.dump(2) + "\n");
                } catch (const std::exception&) {
                }
            }
            std::lock_guard<std::mutex> lock(progressMutex);
            if (io) {
                ++progress.unwritten;
                if (!firstIo) firstIo = io;
            } else {
                ++progress.done;
            }
            if (failed) ++progress.failed;
            if (stopped) ++progress.stopped;
            workSeconds += std::chrono::duration<double>(Clock::now() - caseStart).count();
            progress.elapsedSeconds = std::chrono::duration<double>(Clock::now() - start).count();
            const int ranHere = progress.done + progress.unwritten - progress.skipped;
            const int left = progress.total - progress.done - progress.unwritten;
            const int workers = std::max(1, std::min(left, jobs));
            progress.remainingSeconds = workSeconds / ranHere * left / workers;
            if (options.progress) options.progress(progress);
        }
    };
    if (options.progress) options.progress(progress);
    if (jobs == 1 || todo.size() <= 1) {
        worker(0);
    } else {
        std::vector<std::thread> pool;
        std::exception_ptr error;
        std::mutex errorMutex;
        for (int j = 0; j < jobs; ++j)
            pool.emplace_back([&, j] {
                try {
                    worker(j);
                } catch (...) {
                    std::lock_guard<std::mutex> lock(errorMutex);
                    if (!error) error = std::current_exception();
                    next = todo.size();  // the others stop after their case
                }
            });
        for (auto& t : pool) t.join();
        if (error) std::rethrow_exception(error);
    }
    writeSweepSummary(m.plan, report.cases, {dir}, dir + "/summary.csv");
    report.progress = progress;
    report.wallSeconds = std::chrono::duration<double>(Clock::now() - start).count();
    if (firstIo)
        throw IoError(firstIo->path(), firstIo->error(),
                      std::to_string(progress.unwritten) +
                          " case(s) could not be written and run again on the next run");
    return report;
}

}  // namespace handexo
