#pragma once
// Small helpers shared by the core tests.

#include <string>

#include "TestSupport.h"
#include "handexo/base/Registry.h"
#include "handexo/base/XmlModel.h"
#include "handexo/core/CoreTypes.h"
#include "handexo/core/Model.h"

namespace handexo::test {

inline Registry coreRegistry() {
    Registry r;
    registerCoreTypes(r);
    return r;
}

}  // namespace handexo::test
