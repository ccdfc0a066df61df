// handexo: the command line. Thin: parses arguments and calls the libraries.
// Exit codes: 0 success, 1 internal or environment failure (e.g. a write that failed, with the
// system's reason), 2 bad input (messages on stderr), 3 a run stopped by its watchdog (unstable
// or timeout; its files are written up to that time; or a device run stopped by a fault, its
// session kept up to then).

#include <filesystem>
#include <iostream>

#include "Commands.h"
#include "handexo/base/AtomicFile.h"
#include "handexo/base/Diagnostics.h"

int main(int argc, char** argv) {
    CLI::App app{"handexo: a human hand wearing a 1-DOF rehabilitation exoskeleton, on Simbody"};
    app.require_subcommand(1);
    app.set_version_flag("--version", std::string(HANDEXO_VERSION));
    // plugins are loaded as the option is parsed, before the subcommand runs
    app.add_option_function<std::vector<std::string>>(
           "--plugin",
           [](const std::vector<std::string>& paths) { handexo::cli::loadPlugins(paths); },
           "load a plugin (a shared library adding component types) before the command; "
           "repeatable; HANDEXO_PLUGINS=A.so:B.so loads more")
        ->type_name("PATH.so");
    handexo::cli::addValidateCommand(app);
    handexo::cli::addImportCommand(app);
    handexo::cli::addExportCommand(app);
    handexo::cli::addSchemaCommand(app);
    handexo::cli::addRunCommand(app);
    handexo::cli::addSweepCommand(app);
    handexo::cli::addMergeCommand(app);
    handexo::cli::addPaperCommand(app);
    handexo::cli::addProcessCommand(app);
    handexo::cli::addSynthSessionCommand(app);
    handexo::cli::addCompareCommand(app);
    handexo::cli::addViewCommand(app);
    handexo::cli::addSnapshotCommand(app);
    handexo::cli::addCalibrateCommand(app);
    handexo::cli::addTuneCommand(app);
    handexo::cli::addDeviceCommand(app);
    handexo::cli::addEmulateCommand(app);
    try {
        handexo::cli::loadEnvironmentPlugins();
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        const int code = app.exit(e);
        return code == 0 ? 0 : 2;
    } catch (const handexo::InputError& e) {
        std::cerr << e.what() << '\n';
        return 2;
    } catch (const handexo::cli::RunStopped& e) {
        std::cerr << "handexo: " << e.what() << '\n';
        return 3;
    } catch (const handexo::IoError& e) {
        std::cerr << "handexo: error: " << e.what() << '\n';
        return 1;
    } catch (const std::filesystem::filesystem_error& e) {
        std::cerr << "handexo: error: " << e.what() << '\n';
        return 1;
    } catch (const std::exception& e) {
        std::cerr << "handexo: internal error: " << e.what() << '\n';
        return 1;
    }
    return 0;
}
