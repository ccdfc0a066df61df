#pragma once
// Numbers in messages: short, as a person writes them.

#include <cstdio>
#include <string>

namespace handexo::signal::detail {

inline std::string num(double x) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.6g", x);
    return buffer;
}

}  // namespace handexo::signal::detail
