#pragma once
/// \file
/// Plugins: a shared library that adds component types (muscles, devices, controllers, analyses)
/// to the registry every command of `handexo` uses.
///
/// \par The entry point
/// A plugin defines two functions with C linkage (so that their names are not mangled):
/// \code
/// extern "C" const char* handexo_plugin_version();                 // HANDEXO_VERSION_STRING
/// extern "C" void handexo_register_plugin(handexo::Registry& registry);  // adds its types
/// \endcode
/// The loader (loadPlugin) calls handexo_plugin_version() first and refuses a plugin whose
/// version is not exactly this handexo's (HANDEXO_VERSION_STRING of Version.h): types and
/// their layouts change between versions, so a mismatched plugin would crash instead of
/// failing. Only then does it call handexo_register_plugin. The macro HANDEXO_PLUGIN writes
/// both; its argument names the registry parameter:
/// \code
/// HANDEXO_PLUGIN(registry) {
///     registry.add<LinearMuscleSpec, LinearMuscle>("...", LinearMuscle::attributes(),
///                                                  LinearMuscle::outputs());
/// }
/// \endcode
///
/// \par Building one
/// A CMake `add_library(NAME MODULE ...)` linking the handexo libraries it uses
/// (`handexo::studies`); the `handexo` executable exports its symbols, so the plugin's calls
/// into handexo bind to the executable's copy (docs/extending.md). A plugin stays loaded until
/// the process ends.
///
/// \par Using one
/// `handexo --plugin PATH.so COMMAND ...` (repeatable) or `HANDEXO_PLUGINS=A.so:B.so`; a
/// plugin's types are then used by every command like built-in ones.

#include <string>
#include <vector>

#include "handexo/base/Version.h"

namespace handexo {

class Registry;

/// Name of the version function a plugin exports.
constexpr const char* kPluginVersionSymbol = "handexo_plugin_version";
/// Name of the registration function a plugin exports.
constexpr const char* kPluginRegisterSymbol = "handexo_register_plugin";

/// Loads the shared library at `path` and lets it register its types in `registry`. Throws
/// InputError (exit 2 at the command line) when the file cannot be loaded, lacks the entry
/// points, was built against another handexo version (the message names both), or registers
/// a type that already exists.
void loadPlugin(const std::string& path, Registry& registry);

/// The paths of a `HANDEXO_PLUGINS` value: colon-separated, empty entries skipped.
std::vector<std::string> splitPluginList(const std::string& list);

}  // namespace handexo

/// Defines a plugin's two entry points; the block that follows is the registration function's
/// body, with `registry` (the macro's argument) the Registry to add types to.
#define HANDEXO_PLUGIN(registry)                      \
    extern "C" const char* handexo_plugin_version() { \
        return HANDEXO_VERSION_STRING;                \
    }                                                 \
    extern "C" void handexo_register_plugin(handexo::Registry& registry)
