#pragma once
// Helpers shared by the study tests.

#include <string>

#include "handexo/core/Model.h"
#include "handexo/core/Registry.h"
#include "handexo/core/XmlModel.h"
#include "handexo/studies/StudyTypes.h"

namespace handexo::test {

inline Registry allTypes() {
    Registry r;
    registerAllTypes(r);
    return r;
}

inline std::string modelXml(const std::string& elements) {
    return "<handexo version=\"1\">\n" + elements + "\n</handexo>\n";
}

}  // namespace handexo::test
