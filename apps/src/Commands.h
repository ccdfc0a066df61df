#pragma once
// The handexo subcommands. Each adds itself to the CLI11 app and runs when selected.

#include <CLI/CLI.hpp>
#include <stdexcept>

namespace handexo {
class Registry;
}

namespace handexo::cli {

/// A run that the watchdog stopped (unstable or timeout): its files are written; main prints the
/// message and exits with code 3.
class RunStopped : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// Every component type the command line knows.
const Registry& registry();

void addValidateCommand(CLI::App& app);
void addRunCommand(CLI::App& app);
void addSchemaCommand(CLI::App& app);
void addSweepCommand(CLI::App& app);
void addMergeCommand(CLI::App& app);
void addPaperCommand(CLI::App& app);
void addProcessCommand(CLI::App& app);
void addSynthSessionCommand(CLI::App& app);
void addCompareCommand(CLI::App& app);

}  // namespace handexo::cli
