#include "SessionPaths.h"

#include <cstdlib>
#include <filesystem>

namespace handexo::cli {

std::string modelsDir() {
    if (const char* env = std::getenv("HANDEXO_MODELS_DIR"); env && *env) return env;
    if (std::filesystem::exists(HANDEXO_INSTALLED_MODELS_DIR)) return HANDEXO_INSTALLED_MODELS_DIR;
    return HANDEXO_SOURCE_MODELS_DIR;
}

std::string defaultSessionFile() {
    return modelsDir() + "/sessions/passive_40bpm/session.xml";
}

}  // namespace handexo::cli
