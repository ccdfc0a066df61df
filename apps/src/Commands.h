#pragma once
// The handexo subcommands. Each adds itself to the CLI11 app and runs when selected.

#include <CLI/CLI.hpp>

namespace handexo {
class Registry;
}

namespace handexo::cli {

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
void addCalibrateCommand(CLI::App& app);
void addTuneCommand(CLI::App& app);

}  // namespace handexo::cli
