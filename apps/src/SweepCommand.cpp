// handexo sweep SWEEP.xml --out DIR [--jobs N] [--shard K/N] [--retry-failed] [--sto] [--quiet]
// handexo merge DIR... --out OUT [--allow-missing]
//
// Built with HANDEXO_WITH_MPI, `mpirun -np N handexo sweep ...` runs rank r as shard r+1 of N
// into the one folder DIR (a shared file system), and rank 0 writes the summary of all cases.

#include <filesystem>
#include <iostream>
#include <thread>

#include "Commands.h"
#include "Progress.h"
#include "handexo/base/AtomicFile.h"
#include "handexo/base/Diagnostics.h"
#include "handexo/studies/ParametricStudy.h"
#include "handexo/studies/SweepSummary.h"

#ifdef HANDEXO_WITH_MPI
#include <dlfcn.h>
#include <mpi.h>
#endif

namespace handexo::cli {

namespace {

// "K/N" -> (K, N)
std::pair<int, int> parseShard(const std::string& text) {
    const auto slash = text.find('/');
    try {
        if (slash != std::string::npos) {
            std::size_t used = 0;
            const int k = std::stoi(text.substr(0, slash), &used);
            const std::string rest = text.substr(slash + 1);
            std::size_t usedN = 0;
            const int n = std::stoi(rest, &usedN);
            if (used == slash && usedN == rest.size() && n >= 1 && k >= 1 && k <= n) return {k, n};
        }
    } catch (const std::exception&) {
    }
    throw InputError("--shard '" + text + "': expected K/N with 1 <= K <= N (e.g. 2/8)");
}

// the ranks of an MPI run (1 of 1 without MPI or without mpirun)
struct Ranks {
    int rank = 0, size = 1;
#ifdef HANDEXO_WITH_MPI
    // Ipopt's sequential MUMPS brings libmpiseq, whose stubs MPI_Init, MPI_Comm_rank and
    // MPI_Finalize shadow Open MPI's for the whole process (and must, for MUMPS). So these calls
    // go to Open MPI's own functions, looked up in the library that holds MPI_Comm_size (which
    // the stubs lack).
    using IntFn = int (*)(int*);
    int (*init)(int*, char***) = nullptr;
    int (*commRank)(MPI_Comm, int*) = nullptr;
    int (*commSize)(MPI_Comm, int*) = nullptr;
    int (*barrierFn)(MPI_Comm) = nullptr;
    int (*finalize)() = nullptr;
    IntFn initialized = nullptr, finalized = nullptr;

    template <class F>
    static void find(void* library, const char* name, F& f) {
        f = reinterpret_cast<F>(dlsym(library, name));
        if (!f) throw std::runtime_error(std::string("Open MPI has no ") + name);
    }
#endif
    Ranks() {
#ifdef HANDEXO_WITH_MPI
        Dl_info info{};
        if (!dladdr(reinterpret_cast<void*>(&MPI_Comm_size), &info) || !info.dli_fname)
            throw std::runtime_error("cannot locate the MPI library");
        void* library = dlopen(info.dli_fname, RTLD_NOW | RTLD_NOLOAD);
        if (!library) throw std::runtime_error(std::string("cannot open ") + info.dli_fname);
        find(library, "MPI_Init", init);
        find(library, "MPI_Comm_rank", commRank);
        find(library, "MPI_Comm_size", commSize);
        find(library, "MPI_Barrier", barrierFn);
        find(library, "MPI_Finalize", finalize);
        find(library, "MPI_Initialized", initialized);
        find(library, "MPI_Finalized", finalized);
        int started = 0;
        initialized(&started);
        if (!started) init(nullptr, nullptr);
        commRank(MPI_COMM_WORLD, &rank);
        commSize(MPI_COMM_WORLD, &size);
#endif
    }
    ~Ranks() {
#ifdef HANDEXO_WITH_MPI
        int done = 0;
        finalized(&done);
        if (!done) finalize();
#endif
    }
    void barrier() const {
#ifdef HANDEXO_WITH_MPI
        barrierFn(MPI_COMM_WORLD);
#endif
    }
};

}  // namespace

void addSweepCommand(CLI::App& app) {
    auto* cmd = app.add_subcommand("sweep", "run a parametric sweep of studies");
    struct Options {
        std::string sweep, out, shard;
        int jobs = 0;
        bool retry = false, sto = false, states = false, quiet = false;
        double maxWallTime = -1;
    };
    auto o = std::make_shared<Options>();
    cmd->add_option("SWEEP", o->sweep, "sweep file (.xml)")->required();
    cmd->add_option("--out", o->out, "output folder (summary.csv, plan.json, cases/ID/...)")
        ->required();
    cmd->add_option("--jobs", o->jobs, "worker threads (default: the machine's cores)");
    cmd->add_option("--shard", o->shard, "run only part K of N of the cases (K/N, 1-based)");
    cmd->add_flag("--retry-failed", o->retry, "rerun cases recorded as failed");
    cmd->add_flag("--sto", o->sto, "also write each case's timeseries.sto");
    cmd->add_flag("--states", o->states,
                  "also write each case's states.csv and model.xml (handexo view DIR/cases/ID)");
    cmd->add_flag("--quiet", o->quiet, "no progress bar");
    cmd->add_option("--max-wall-time", o->maxWallTime,
                    "wall-time limit of each case in seconds (status timeout)")
        ->check(CLI::NonNegativeNumber);
    cmd->callback([o] {
        const Ranks ranks;
        SweepOptions options;
        options.maxWallTime = o->maxWallTime;
        options.jobs = o->jobs;
        options.retryFailed = o->retry;
        options.writeSto = o->sto;
        options.writeStates = o->states;
        if (!o->shard.empty()) std::tie(options.shard, options.shards) = parseShard(o->shard);
        if (ranks.size > 1) {
            if (!o->shard.empty()) throw InputError("--shard cannot be combined with mpirun");
            options.shard = ranks.rank + 1;
            options.shards = ranks.size;
            if (options.jobs == 0)  // share the node's cores among its ranks
                options.jobs = std::max(1, int(std::thread::hardware_concurrency()) / ranks.size);
        }
        const ParametricStudy study(readSweepFile(o->sweep, registry()), registry());
        ProgressBar bar(ranks.size > 1 ? "sweep rank " + std::to_string(ranks.rank) : "sweep",
                        o->quiet);
        options.progress = [&](const SweepProgress& p) {
            bar.update(
                p.total ? double(p.done) / p.total : 1.0,
                std::to_string(p.done) + "/" + std::to_string(p.total) + " cases, " +
                    std::to_string(p.failed) + " failed" +
                    (p.stopped ? ", " + std::to_string(p.stopped) + " unstable/timeout" : "") +
                    (p.unwritten ? ", " + std::to_string(p.unwritten) + " not written" : "") +
                    (p.skipped ? ", " + std::to_string(p.skipped) + " already done" : ""));
        };
        const SweepReport report = study.run(o->out, options);
        ranks.barrier();
        if (ranks.size > 1 && ranks.rank == 0) {
            std::vector<std::size_t> all(study.plan().cases.size());
            for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
            writeSweepSummary(study.plan(), all, {o->out}, o->out + "/summary.csv");
        }
        if (!o->quiet && ranks.rank == 0)
            std::cerr << "\nsweep '" << study.plan().name << "': " << report.progress.done << " of "
                      << report.progress.total << " cases complete (" << report.progress.failed
                      << " failed, " << report.progress.stopped << " unstable or timed out, "
                      << report.progress.skipped << " from before) in " << report.wallSeconds
                      << " s; wrote " << o->out << "/summary.csv\n";
    });
}

void addMergeCommand(CLI::App& app) {
    auto* cmd = app.add_subcommand("merge", "join the folders of a sharded sweep into one summary");
    struct Options {
        std::vector<std::string> dirs;
        std::string out;
        bool allowMissing = false;
    };
    auto o = std::make_shared<Options>();
    cmd->add_option("DIR", o->dirs, "shard output folders of one sweep")->required();
    cmd->add_option("--out", o->out, "folder for the merged summary.csv and plan.json")->required();
    cmd->add_flag("--allow-missing", o->allowMissing,
                  "write the summary even if some cases are in no folder (status 'missing')");
    cmd->callback([o] {
        const SweepPlan plan = readSweepPlan(o->dirs.front());
        for (const auto& dir : o->dirs)
            if (!(readSweepPlan(dir) == plan))
                throw InputError(dir + "/plan.json: not the plan of " + o->dirs.front() +
                                 " (another sweep, or the sweep file changed)");
        std::vector<std::size_t> all(plan.cases.size());
        for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
        int missing = 0;
        for (const SweepCase& c : plan.cases) {
            bool found = false;
            for (const auto& dir : o->dirs)
                found = found || readCaseOutcome(dir, c).status != CaseOutcome::Status::Missing;
            if (!found) {
                if (missing < 5) std::cerr << "merge: case '" << c.id << "' is in no folder\n";
                ++missing;
            }
        }
        if (missing && !o->allowMissing)
            throw InputError("merge: " + std::to_string(missing) + " of " +
                             std::to_string(plan.cases.size()) +
                             " cases are in none of the folders (a shard not run or not "
                             "finished?); nothing written. --allow-missing writes them as missing");
        std::filesystem::create_directories(o->out);
        writeFileAtomically(o->out + "/plan.json", plan.toJson().dump(2) + "\n");
        writeSweepSummary(plan, all, o->dirs, o->out + "/summary.csv");
        std::cerr << "merged " << plan.cases.size() - missing << " cases of '" << plan.name
                  << "' into " << o->out << "/summary.csv\n";
    });
}

}  // namespace handexo::cli
