#pragma once
// What every test suite shares: small inline models and the text of an expected InputError.

#include <string>

#include "handexo/core/Diagnostics.h"

namespace handexo::test {

/// Wraps component elements in a version-1 root; line 2 is the first element.
inline std::string modelXml(const std::string& elements) {
    return "<handexo version=\"1\">\n" + elements + "\n</handexo>\n";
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

}  // namespace handexo::test
