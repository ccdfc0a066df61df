#include "handexo/base/Plugin.h"

#include <dlfcn.h>

#include <sstream>

#include "handexo/base/Diagnostics.h"
#include "handexo/base/Registry.h"

namespace handexo {

namespace {
using VersionFunction = const char* (*)();
using RegisterFunction = void (*)(Registry&);

InputError pluginError(const std::string& path, const std::string& what) {
    return InputError("plugin " + path + ": " + what);
}

void* findSymbol(void* library, const std::string& path, const char* symbol) {
    void* address = dlsym(library, symbol);
    if (!address)
        throw pluginError(path, std::string("has no entry point ") + symbol +
                                    " (define it with HANDEXO_PLUGIN, handexo/base/Plugin.h)");
    return address;
}
}  // namespace

void loadPlugin(const std::string& path, Registry& registry) {
    // resolve every symbol now: a missing one is an error here, not a crash later
    void* library = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!library) throw pluginError(path, std::string("cannot be loaded: ") + dlerror());
    // check the version before any of the plugin's code touches a handexo type
    const auto version =
        reinterpret_cast<VersionFunction>(findSymbol(library, path, kPluginVersionSymbol));
    // (copied: the text lives in the library, which a refusal unloads)
    const char* text = version();
    const std::string built = text ? text : "(no version)";
    if (built != HANDEXO_VERSION_STRING) {
        dlclose(library);
        throw pluginError(path, "was built against handexo " + built + ", but this is handexo " +
                                    HANDEXO_VERSION_STRING + "; rebuild it against this version");
    }
    const auto add =
        reinterpret_cast<RegisterFunction>(findSymbol(library, path, kPluginRegisterSymbol));
    try {
        add(registry);
    } catch (const std::exception& e) {
        throw pluginError(path, std::string("failed to register its types: ") + e.what());
    }
    // the library stays loaded: the registry now holds functions of it
}

std::vector<std::string> splitPluginList(const std::string& list) {
    std::vector<std::string> paths;
    std::stringstream in(list);
    std::string path;
    while (std::getline(in, path, ':'))
        if (!path.empty()) paths.push_back(path);
    return paths;
}

}  // namespace handexo
