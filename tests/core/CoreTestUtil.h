#pragma once
// Small helpers shared by the core tests.

#include <string>

#include "handexo/core/Model.h"
#include "handexo/core/Registry.h"
#include "handexo/core/XmlModel.h"

namespace handexo::test {

inline Registry coreRegistry() {
    Registry r;
    registerCoreTypes(r);
    return r;
}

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
