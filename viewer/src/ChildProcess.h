#pragma once
// Runs a program with a deadline (Chromium, ffmpeg): no shell, its output into files, the whole
// process group killed when the deadline passes (Chromium starts helper processes).

#include <string>
#include <vector>

namespace handexo::detail {

struct ChildResult {
    int exitCode = -1;      ///< the program's exit status (-1: killed or did not start)
    bool timedOut = false;  ///< killed at the deadline
};

/// Runs argv[0] (looked up on PATH) with `argv`; stdout into `stdoutPath`, stderr into
/// `stderrPath` ("" : discarded).
ChildResult runChild(const std::vector<std::string>& argv, const std::string& stdoutPath,
                     const std::string& stderrPath, double timeoutSeconds);

/// The full path of `program` on PATH, or "" (a name with a '/' is returned when executable).
std::string findOnPath(const std::string& program);

}  // namespace handexo::detail
