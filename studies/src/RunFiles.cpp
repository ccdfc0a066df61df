#include "handexo/studies/RunFiles.h"

#include <filesystem>
#include <fstream>

#include "handexo/base/AtomicFile.h"
#include "handexo/base/Diagnostics.h"

namespace handexo {

void writeRunFiles(const StudyRun& run, const std::string& dir, bool sto) {
    std::filesystem::create_directories(dir);
    writeCsv(run.table, dir + "/timeseries.csv");
    if (sto) writeSto(run.table, dir + "/timeseries.sto");
    writeFileAtomically(dir + "/summary.json", run.summary.dump(2) + "\n");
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
