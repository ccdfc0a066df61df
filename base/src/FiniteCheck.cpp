#include "handexo/base/FiniteCheck.h"

#include <cmath>

namespace handexo {

std::vector<NonFinite> findNonFinite(const Table& table) {
    std::vector<NonFinite> out;
    for (std::size_t c = 0; c < table.columnCount(); ++c) {
        const std::vector<double>& x = table.column(c);
        NonFinite f;
        for (std::size_t r = 0; r < x.size(); ++r) {
            if (std::isfinite(x[r])) continue;
            if (f.count++ == 0) {
                f.row = r;
                f.value = x[r];
            }
        }
        if (f.count) {
            f.column = table.columns()[c];
            out.push_back(f);
        }
    }
    return out;
}

namespace {
void walk(const nlohmann::json& j, const std::string& key, bool nullIsNumber,
          std::vector<std::string>& out) {
    if (j.is_object()) {
        for (auto it = j.begin(); it != j.end(); ++it)
            walk(it.value(), key.empty() ? it.key() : key + "." + it.key(), nullIsNumber, out);
    } else if (j.is_array()) {
        for (std::size_t i = 0; i < j.size(); ++i)
            walk(j[i], key + "[" + std::to_string(i) + "]", nullIsNumber, out);
    } else if ((j.is_number_float() && !std::isfinite(j.get<double>())) ||
               (nullIsNumber && j.is_null())) {
        out.push_back(key);
    }
}
}  // namespace

std::vector<std::string> findNonFinite(const nlohmann::json& j, bool nullIsNumber) {
    std::vector<std::string> out;
    walk(j, "", nullIsNumber, out);
    return out;
}

}  // namespace handexo
