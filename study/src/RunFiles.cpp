#include "handexo/study/RunFiles.h"

#include <filesystem>
#include <fstream>

#include "handexo/base/AtomicFile.h"
#include "handexo/base/Diagnostics.h"
#include "handexo/base/XmlModel.h"
#include "handexo/core/Geometry.h"

namespace handexo {

void writeRunFiles(const StudyRun& run, const std::string& dir, const RunFileOptions& options) {
    namespace fs = std::filesystem;
    fs::create_directories(dir);
    // a rerun into an old folder leaves no file of the old run behind
    if (!options.modelXml.empty())
        writeFileAtomically(dir + "/model.xml", options.modelXml);
    else
        fs::remove(dir + "/model.xml");
    if (options.states && run.states.rowCount() > 0)
        writeCsv(run.states, dir + "/states.csv");
    else
        fs::remove(dir + "/states.csv");
    const std::string csv = toCsv(run.table);
    writeFileAtomically(dir + "/timeseries.csv", csv);
    if (options.sto) writeFileAtomically(dir + "/timeseries.sto", toSto(run.table, csv));
    writeFileAtomically(dir + "/summary.json", run.summary.dump(2) + "\n");
}

void writeRunFiles(const StudyRun& run, const std::string& dir, bool sto) {
    RunFileOptions options;
    options.sto = sto;
    writeRunFiles(run, dir, options);
}

std::string runModelXml(const ModelSpec& spec, const Registry& registry) {
    ModelSpec copy = spec;
    makeGeometryPathsAbsolute(copy);
    return writeModelXml(copy, registry);
}

nlohmann::json readRunSummary(const std::string& dir) {
    const std::string path = dir + "/summary.json";
    std::ifstream in(path);
    if (!in) throw InputError(path + ": cannot open (is this a run folder?)");
    try {
        return nlohmann::json::parse(in);
    } catch (const nlohmann::json::exception& e) {
        throw InputError(path + ": not valid JSON: " + e.what());
    }
}

}  // namespace handexo
