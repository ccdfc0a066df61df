#include "handexo/study/StudyFileRun.h"

#include <Simbody.h>

#include "handexo/base/XmlModel.h"
#include "handexo/core/Model.h"
#include "handexo/study/RunFiles.h"
#include "handexo/study/StudyEdit.h"
#include "handexo/study/StudySettings.h"
#include "handexo/study/SummaryKeys.h"

namespace handexo {

StudyRun runStudyFile(const StudyFileRunOptions& options, const Registry& registry,
                      const std::function<void(double)>& progress) {
    ModelSpec spec = readModelFile(options.study, registry);
    applyStudyEdits(registry, spec, options.edits);
    setMaxWallTime(spec, options.maxWallTime);
    const Model model(std::move(spec), registry);
    const HybridStudy study(model);
    StudyRun run = study.run(model.initialState(), progress);
    // what reading said (an included .osim's notes) goes with the run's own warnings
    for (const std::string& w : model.spec().warnings)
        run.summary[summary_keys::kWarnings].push_back(w);
    RunFileOptions files;
    files.states = true;
    files.modelXml = runModelXml(model.spec(), registry);
    writeRunFiles(run, options.out, files);
    return run;
}

}  // namespace handexo
