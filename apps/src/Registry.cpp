#include "handexo/base/Registry.h"

#include "Commands.h"
#include "handexo/studies/StudyTypes.h"

namespace handexo::cli {

const Registry& registry() {
    // immutable once filled: every type of every library
    static const Registry all = [] {
        Registry r;
        registerAllTypes(r);
        return r;
    }();
    return all;
}

}  // namespace handexo::cli
