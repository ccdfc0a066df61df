// A plugin that claims another handexo version: the loader must refuse it before calling its
// registration function (which would abort the process).

#include <cstdlib>

namespace handexo {
class Registry;
}

extern "C" const char* handexo_plugin_version() {
    return "0.0.0-other";
}

extern "C" void handexo_register_plugin(handexo::Registry&) {
    std::abort();
}
