#include "Progress.h"

#include <cstdio>

namespace handexo::cli {

ProgressBar::ProgressBar(std::string label, bool quiet)
    : m_label(std::move(label)), m_quiet(quiet), m_start(std::chrono::steady_clock::now()) {}

ProgressBar::~ProgressBar() {
    if (m_shown) std::fputc('\n', stderr);
}

void ProgressBar::update(double fraction, const std::string& detail) {
    if (m_quiet) return;
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - m_start).count();
    if (elapsed < 1.0 && !m_shown) return;
    m_shown = true;
    const int width = 30, filled = int(fraction * width + 0.5);
    const double left = fraction > 0 ? elapsed * (1 - fraction) / fraction : 0;
    std::fprintf(stderr, "\r%s [%.*s%*s] %3.0f%%  %.0f s left  %s", m_label.c_str(), filled,
                 "##############################", width - filled, "", 100 * fraction, left,
                 detail.c_str());
    std::fflush(stderr);
}

}  // namespace handexo::cli
