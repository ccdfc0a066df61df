#pragma once
// Running the handexo command as a user does, for the CLI tests.

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "TestSupport.h"

namespace handexo::test {

struct CommandResult {
    int code = -1;
    std::string out, err;
};

/// A folder of the running test's own, emptied (ctest runs tests in parallel processes).
inline std::filesystem::path testScratch(const std::string& suite) {
    const std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    const auto dir = std::filesystem::temp_directory_path() / suite / test;
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

inline std::string readText(const std::filesystem::path& p) {
    std::stringstream s;
    s << std::ifstream(p).rdbuf();
    return s.str();
}

/// Runs `handexo ARGS` in `dir` (so relative paths land there) with stdout and stderr captured
/// in files of `dir`; `prefix` goes before the command (e.g. "timeout 30 ").
inline CommandResult runHandexo(const std::string& args, const std::filesystem::path& dir,
                                const std::string& prefix = "") {
    const std::string out = (dir / "stdout").string(), err = (dir / "stderr").string();
    const std::string command = "cd '" + dir.string() + "' && " + prefix +
                                std::string(HANDEXO_EXE) + " " + args + " >" + out + " 2>" + err;
    CommandResult r;
    const int status = std::system(command.c_str());
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = readText(out);
    r.err = readText(err);
    return r;
}

inline std::string modelFile(const std::string& name) {
    return std::string(HANDEXO_MODELS_DIR) + "/" + name;
}

}  // namespace handexo::test
