// handexo view RUN_DIR|MODEL.xml ... [--out FILE.html] [--label NAME ...]: the runs in 3D, in one
// self-contained page that opens from file:// with no server and no network.

#include <filesystem>
#include <iostream>

#include "Commands.h"
#include "handexo/viewer/ViewerData.h"
#include "handexo/viewer/ViewerPage.h"

namespace handexo::cli {

std::string defaultViewPath(const std::string& source) {
    namespace fs = std::filesystem;
    if (fs::is_directory(source)) return (fs::path(source) / "view.html").string();
    return fs::path(source).stem().string() + "_view.html";
}

void writeViewFor(const std::vector<std::string>& sources, const std::vector<std::string>& labels,
                  const std::string& out) {
    requireViewerTemplate();  // before the work: what to install, if it is missing
    writeViewerPage(makeViewerData(sources, labels, registry()), out);
}

void addViewCommand(CLI::App& app) {
    auto* cmd = app.add_subcommand(
        "view", "draw runs (or a model at rest) in 3D: one HTML page that opens from file://");
    struct Options {
        std::vector<std::string> sources, labels;
        std::string out;
        bool quiet = false;
    };
    auto o = std::make_shared<Options>();
    cmd->add_option("SOURCE", o->sources,
                    "run folders (from handexo run) or model files; several runs of one model "
                    "share one page")
        ->required();
    cmd->add_option("--out", o->out,
                    "the page (default: RUN_DIR/view.html, or MODEL_view.html for a model file)");
    cmd->add_option("--label", o->labels, "the name of each run on the page (default: its folder)");
    cmd->add_flag("--quiet", o->quiet, "print nothing");
    cmd->callback([o] {
        const std::string out = o->out.empty() ? defaultViewPath(o->sources.front()) : o->out;
        writeViewFor(o->sources, o->labels, out);
        if (!o->quiet) std::cerr << "wrote " << out << " (open it in a browser)\n";
    });
}

}  // namespace handexo::cli
