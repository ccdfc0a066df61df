#pragma once
/// \file
/// Whole runs of one study under many sets of COMPONENT.ATTRIBUTE=VALUE edits, in memory, on a
/// pool of threads: what a calibration's finite differences and a tuning's evaluations need.
///
/// \par One built system per worker
/// As in ParametricStudy: an edit of a value the State holds (Attribute::inState) or of
/// the study's settings (Study, LoadSharing, ...) runs on an already built Model; any other edit
/// builds a Model for its values. Each worker thread keeps its own Models (Simbody 3.7's CPodes
/// integrator cannot integrate on one System from two threads), kept between calls of run().

#include <memory>
#include <string>
#include <vector>

#include "handexo/base/ModelSpec.h"
#include "handexo/studies/HybridStudy.h"
#include "handexo/studies/SweepPlan.h"

namespace handexo {

class Registry;

/// One run of a batch: its result, or why it failed.
struct RunOutcome {
    /// The run ended with status ok: not when it threw, nor when the watchdog stopped it
    bool ok = false;
    /// the run (the table only holds RunBatchOptions::columns); a stopped one's rows end there
    StudyRun run;
    /// when not ok: the exception's message, or "unstable: ..." / "timeout: ..." and the cause
    std::string error;
};

struct RunBatchOptions {
    int jobs = 1;  ///< worker threads (0: the machine's cores)
    /// table columns to keep in each outcome (empty: all; "time" is always kept)
    std::vector<std::string> columns;
};

class RunBatch {
public:
    /// `study`: a study's spec, e.g. readModelFile(...) with fixed edits applied. Keeps a copy of
    /// both.
    RunBatch(ModelSpec study, const Registry& registry, RunBatchOptions options = {});
    ~RunBatch();

    const ModelSpec& study() const;
    const Registry& registry() const;
    int jobs() const;
    /// Runs finished (or failed) so far, over every call.
    int runsUsed() const;

    /// Runs `cases` (each a list of edits applied in order to the study) and returns their
    /// outcomes in the same order. A run that throws is recorded as failed. An edit that names
    /// no component or attribute of the study, or a value its attribute rejects, throws
    /// InputError before anything runs. One call at a time.
    std::vector<RunOutcome> run(const std::vector<std::vector<SweepSetting>>& cases) const;

private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

}  // namespace handexo
