#pragma once
// Where the shipped models and the default session are, for commands run without a file.

#include <string>

namespace handexo::cli {

/// The models folder: $HANDEXO_MODELS_DIR, else the installed one, else the source tree's.
std::string modelsDir();
/// The shipped session file (models/sessions/passive_40bpm/session.xml).
std::string defaultSessionFile();

}  // namespace handexo::cli
