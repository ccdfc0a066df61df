// handexo export MODEL.xml --out MODEL.osim [--strict] [--motion RUN/states.csv]: a handexo model
// as an OpenSim 4 file, and a run's states as its motion.

#include <iostream>

#include "Commands.h"
#include "handexo/osimtranslate/ExportOsimFile.h"

namespace handexo::cli {

void addExportCommand(CLI::App& app) {
    auto* cmd =
        app.add_subcommand("export",
                           "write a handexo model as an OpenSim model (.osim, version 40600; "
                           "docs/opensim.md)");
    auto options = std::make_shared<ExportOsimFileOptions>();
    cmd->add_option("MODEL", options->input, "the handexo model file (.xml)")->required();
    cmd->add_option("--out", options->output, "the OpenSim model to write (.osim)")->required();
    cmd->add_flag("--strict", options->strict,
                  "an element left out (no OpenSim equivalent) is an error (exit 2, nothing "
                  "written), not a warning");
    cmd->add_option("--motion", options->motion,
                    "a run's states.csv (handexo run --out RUN) to write as an OpenSim motion "
                    "beside the model: MODEL.mot, coordinates in degrees (inDegrees=yes)");
    cmd->callback([options] { exportOsimToFile(*options, registry(), std::cerr); });
}

}  // namespace handexo::cli
