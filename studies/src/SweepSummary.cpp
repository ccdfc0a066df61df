#include "handexo/studies/SweepSummary.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "handexo/core/AtomicFile.h"
#include "handexo/core/Diagnostics.h"

namespace handexo {

namespace {

std::optional<nlohmann::json> readJson(const std::string& path) {
    std::ifstream in(path);
    if (!in) return std::nullopt;
    try {
        return nlohmann::json::parse(in);
    } catch (const nlohmann::json::exception&) {
        return std::nullopt;  // a torn file counts as absent; the case reruns
    }
}

std::string number(double v) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.15g", v);
    return buffer;
}

std::string csvField(const std::string& text) {
    if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
    std::string quoted = "\"";
    for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
    return quoted + "\"";
}

}  // namespace

std::string caseDir(const std::string& dir, const SweepCase& c) {
    return dir + "/cases/" + c.id;
}

std::string toString(CaseOutcome::Status s) {
    switch (s) {
        case CaseOutcome::Status::Done:
            return "done";
        case CaseOutcome::Status::Failed:
            return "failed";
        case CaseOutcome::Status::Missing:
            return "missing";
    }
    return "missing";
}

CaseOutcome readCaseOutcome(const std::string& dir, const SweepCase& c) {
    CaseOutcome outcome;
    const std::string folder = caseDir(dir, c);
    const auto recorded = readJson(folder + "/case.json");
    if (!recorded || (*recorded)["settings"] != caseRecord(c)["settings"] ||
        (*recorded)["id"] != c.id)
        return outcome;  // absent, or a different case under this id: rerun
    if (const auto summary = readJson(folder + "/summary.json")) {
        outcome.status = CaseOutcome::Status::Done;
        outcome.summary = *summary;
    } else if (const auto failed = readJson(folder + "/failed.json")) {
        outcome.status = CaseOutcome::Status::Failed;
        outcome.message = failed->value("message", "");
    }
    return outcome;
}

nlohmann::json caseRecord(const SweepCase& c) {
    nlohmann::json settings = nlohmann::json::array();
    for (const auto& s : c.settings) settings.push_back(s.text());
    return {{"id", c.id},
            {"study", std::filesystem::path(c.study).filename().string()},
            {"settings", settings}};
}

void flattenSummary(const nlohmann::json& j, const std::string& prefix,
                    std::vector<std::pair<std::string, std::string>>& out) {
    for (auto it = j.begin(); it != j.end(); ++it) {
        const std::string key = prefix.empty() ? it.key() : prefix + "." + it.key();
        const nlohmann::json& v = it.value();
        if (v.is_object())
            flattenSummary(v, key, out);
        else if (v.is_number())
            out.emplace_back(key, number(v.get<double>()));
        else if (v.is_boolean())
            out.emplace_back(key, v.get<bool>() ? "true" : "false");
        else if (v.is_string())
            out.emplace_back(key, v.get<std::string>());
        else
            out.emplace_back(key, v.dump());
    }
}

int writeSweepSummary(const SweepPlan& plan, const std::vector<std::size_t>& cases,
                      const std::vector<std::string>& dirs, const std::string& path) {
    struct Row {
        const SweepCase* c;
        CaseOutcome outcome;
        std::map<std::string, std::string> values;
    };
    std::vector<Row> rows;
    std::set<std::string> keys;
    int incomplete = 0;
    for (std::size_t i : cases) {
        Row row{&plan.cases.at(i), {}, {}};
        for (const auto& dir : dirs) {
            row.outcome = readCaseOutcome(dir, *row.c);
            if (row.outcome.status != CaseOutcome::Status::Missing) break;
        }
        if (row.outcome.status != CaseOutcome::Status::Done) ++incomplete;
        std::vector<std::pair<std::string, std::string>> flat;
        flattenSummary(row.outcome.summary, "", flat);
        for (auto& [k, v] : flat) {
            keys.insert(k);
            row.values[k] = std::move(v);
        }
        rows.push_back(std::move(row));
    }
    std::ostringstream out;
    out << "case,status,message,study";
    for (const auto& p : plan.parameters) out << ',' << csvField(p);
    for (const auto& k : keys) out << ',' << csvField(k);
    out << '\n';
    for (const Row& row : rows) {
        out << csvField(row.c->id) << ',' << toString(row.outcome.status) << ','
            << csvField(row.outcome.message) << ','
            << csvField(std::filesystem::path(row.c->study).filename().string());
        for (const auto& p : plan.parameters) {
            std::string value;  // the last setting of p wins, as when applied in order
            for (const auto& s : row.c->settings)
                if (s.parameter() == p) value = s.value;
            out << ',' << csvField(value);
        }
        for (const auto& k : keys) {
            const auto it = row.values.find(k);
            out << ',' << (it == row.values.end() ? "" : csvField(it->second));
        }
        out << '\n';
    }
    writeFileAtomically(path, out.str());
    return incomplete;
}

SweepPlan readSweepPlan(const std::string& dir) {
    const std::string path = dir + "/plan.json";
    const auto j = readJson(path);
    if (!j) throw InputError(path + ": cannot read a sweep plan (is this a sweep folder?)");
    try {
        return SweepPlan::fromJson(*j);
    } catch (const std::exception& e) {
        throw InputError(path + ": not a sweep plan: " + e.what());
    }
}

}  // namespace handexo
