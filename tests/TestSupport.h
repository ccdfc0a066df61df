#pragma once
// What every test suite shares: small inline models and the text of an expected InputError.

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "handexo/base/Diagnostics.h"

namespace handexo::test {

/// Wraps component elements in a version-1 root; line 2 is the first element.
inline std::string modelXml(const std::string& elements) {
    return "<handexo version=\"1\">\n" + elements + "\n</handexo>\n";
}

/// Writes `text` to TMP/`folder`/`name` (folders created) and returns the path.
inline std::string writeTempFile(const std::string& folder, const std::string& name,
                                 const std::string& text) {
    const auto p = std::filesystem::temp_directory_path() / folder / name;
    std::filesystem::create_directories(p.parent_path());
    std::ofstream(p) << text;
    return p.string();
}

/// The message of the InputError that `f` throws ("" if it throws none).
template <class F>
std::string inputErrorOf(F&& f) {
    try {
        f();
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

/// A summary.csv without its columns of times (timing.*, wall_time_s), which vary run to run.
inline std::string withoutTimes(const std::string& csv) {
    std::stringstream in(csv);
    std::vector<bool> keep;
    std::string out;
    for (std::string line; std::getline(in, line);) {
        std::vector<std::string> fields(1);
        bool quoted = false;
        for (char c : line) {
            if (c == '"') quoted = !quoted;
            if (c == ',' && !quoted)
                fields.emplace_back();
            else
                fields.back() += c;
        }
        if (keep.empty())
            for (const auto& f : fields)
                keep.push_back(f.rfind("timing.", 0) != 0 && f != "wall_time_s");
        for (std::size_t i = 0; i < fields.size(); ++i)
            if (i < keep.size() && keep[i]) out += fields[i] + ",";
        out += "\n";
    }
    return out;
}

}  // namespace handexo::test
