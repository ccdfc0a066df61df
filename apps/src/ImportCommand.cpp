// handexo import MODEL.osim --out MODEL.xml [--strict]: an OpenSim model as a handexo model file.

#include <iostream>

#include "Commands.h"
#include "handexo/osimtranslate/ImportOsimFile.h"

namespace handexo::cli {

void addImportCommand(CLI::App& app) {
    auto* cmd = app.add_subcommand(
        "import",
        "translate an OpenSim model (.osim, any version 10901-40600) into a handexo "
        "model file (docs/opensim.md)");
    auto options = std::make_shared<ImportOsimFileOptions>();
    cmd->add_option("MODEL", options->input, "the OpenSim model (.osim)")->required();
    cmd->add_option("--out", options->output, "the handexo model file to write (.xml)")->required();
    cmd->add_flag("--strict", options->strict,
                  "an element left out is an error (exit 2, nothing written), not a warning");
    cmd->add_flag("--apply-renamed-defaults", options->applyRenamedDefaults,
                  "apply <defaults> written under a renamed type (Lee et al.'s "
                  "Schutte1993Muscle), as the OpenSim that wrote the file did; OpenSim 4 skips "
                  "them");
    cmd->callback([options] { importOsimToFile(*options, registry(), std::cerr); });
}

}  // namespace handexo::cli
