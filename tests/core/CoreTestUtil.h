#pragma once
// Small helpers shared by the core tests.

#include <string>

#include "TestSupport.h"
#include "handexo/core/Model.h"
#include "handexo/core/Registry.h"
#include "handexo/core/XmlModel.h"

namespace handexo::test {

inline Registry coreRegistry() {
    Registry r;
    registerCoreTypes(r);
    return r;
}

}  // namespace handexo::test
