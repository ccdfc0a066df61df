#pragma once
// What the paper's reports share: a number as text and a number of a case's summary.

#include <cmath>
#include <cstdio>
#include <string>

#include "handexo/paper/PaperReport.h"

namespace handexo::detail {

/// `v` through printf's `format` (one conversion of a double).
inline std::string fmt(const char* format, double v) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, format, v);
    return buffer;
}

/// The number `key` of the case's summary.json, NaN when it has none (a case that did not end ok).
inline double get(const PaperCase& c, const std::string& key) {
    const auto it = c.summary.find(key);
    return it == c.summary.end() || !it->is_number() ? NAN : it->get<double>();
}

}  // namespace handexo::detail
