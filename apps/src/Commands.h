#pragma once
// The handexo subcommands. Each adds itself to the CLI11 app and runs when selected.

#include <CLI/CLI.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "handexo/batch/SweepPlan.h"

namespace handexo {
class ModelSpec;
class Registry;
}  // namespace handexo

namespace handexo::cli {

/// A run that the watchdog stopped (unstable or timeout): its files are written; main prints the
/// message and exits with code 3.
class RunStopped : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// Every component type the command line knows: the libraries' and the loaded plugins'.
const Registry& registry();
/// Loads plugins (handexo/base/Plugin.h) into registry(); call before any command runs.
void loadPlugins(const std::vector<std::string>& paths);
/// Loads the plugins the HANDEXO_PLUGINS variable lists (colon-separated).
void loadEnvironmentPlugins();

void addValidateCommand(CLI::App& app);
void addImportCommand(CLI::App& app);
void addExportCommand(CLI::App& app);
void addRunCommand(CLI::App& app);
void addSchemaCommand(CLI::App& app);
void addSweepCommand(CLI::App& app);
void addMergeCommand(CLI::App& app);
void addPaperCommand(CLI::App& app);
void addProcessCommand(CLI::App& app);
void addSynthSessionCommand(CLI::App& app);
void addCompareCommand(CLI::App& app);
void addCalibrateCommand(CLI::App& app);
void addTuneCommand(CLI::App& app);
void addViewCommand(CLI::App& app);
void addSnapshotCommand(CLI::App& app);
void addDeviceCommand(CLI::App& app);
void addEmulateCommand(CLI::App& app);

/// The page `handexo view` writes for one source when --out is not given.
std::string defaultViewPath(const std::string& source);
/// Writes the viewer page of `sources` to `out` (InputError when the page template is missing).
void writeViewFor(const std::vector<std::string>& sources, const std::vector<std::string>& labels,
                  const std::string& out);

}  // namespace handexo::cli
