// handexo validate FILE [--json]: read, build the Simbody system, print its summary.

#include <iostream>
#include <nlohmann/json.hpp>

#include "Commands.h"
#include "handexo/base/XmlModel.h"
#include "handexo/core/Model.h"
#include "handexo/core/ModelSummary.h"

namespace handexo::cli {

void addValidateCommand(CLI::App& app) {
    auto* cmd = app.add_subcommand("validate", "read a model file, build it and print a summary");
    auto file = std::make_shared<std::string>();
    auto json = std::make_shared<bool>(false);
    cmd->add_option("FILE", *file, "model file (.xml)")->required();
    cmd->add_flag("--json", *json, "print the summary as JSON");
    cmd->callback([file, json] {
        ModelSpec spec = readModelFile(*file, registry());
        for (const std::string& w : spec.warnings) std::cerr << w << '\n';  // an .osim include's
        Model model(std::move(spec), registry());
        const nlohmann::json summary = summarizeModel(model);
        if (*json) {
            std::cout << summary.dump(2) << '\n';
        } else {
            std::cout << formatSummary(summary);
        }
    });
}

}  // namespace handexo::cli
