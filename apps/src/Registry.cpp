#include "Commands.h"
#include "handexo/core/Registry.h"

namespace handexo::cli {

const Registry& registry() {
    static const Registry all = [] {
        Registry r;
        registerCoreTypes(r);
        return r;
    }();
    return all;
}

}  // namespace handexo::cli
