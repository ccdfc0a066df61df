#pragma once
// A progress bar on stderr that appears only once a task has run for a second.

#include <chrono>
#include <string>

namespace handexo::cli {

class ProgressBar {
public:
    ProgressBar(std::string label, bool quiet);
    ~ProgressBar();
    /// fraction in [0, 1]; `detail` is shown after the bar (e.g. "12 done, 1 failed")
    void update(double fraction, const std::string& detail = "");

private:
    std::string m_label;
    bool m_quiet;
    bool m_shown = false;
    std::chrono::steady_clock::time_point m_start;
};

}  // namespace handexo::cli
