#pragma once
// Helpers shared by the study tests.

#include <string>

#include "TestSupport.h"
#include "handexo/base/Registry.h"
#include "handexo/base/XmlModel.h"
#include "handexo/core/Model.h"
#include "handexo/studies/StudyTypes.h"

namespace handexo::test {

inline Registry allTypes() {
    Registry r;
    registerAllTypes(r);
    return r;
}

}  // namespace handexo::test
