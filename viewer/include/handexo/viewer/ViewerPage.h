#pragma once
/// \file
/// The viewer page: one self-contained HTML file (three.js and the page's code bundled in at
/// build time, the data inline as JSON) that opens from file:// with no server and no network.
///
/// The page template is built by the CMake target `handexo_viewer_page` (viewer/README.md) when
/// node and npm are installed. It is looked for in $HANDEXO_VIEWER_PAGE, then in the build tree,
/// then in the installed share/handexo/viewer/.

#include <nlohmann/json_fwd.hpp>
#include <string>

namespace handexo {

/// The page template's path, or "" when it was not built.
std::string findViewerTemplate();
/// findViewerTemplate(), or an InputError saying what to install and build.
std::string requireViewerTemplate();

/// The page for `data` (ViewerData.h) from the template text: the data goes into the template's
/// `<script type="application/json" id="handexo-data">`, every `<` escaped so that no string in
/// it can end the element.
std::string makeViewerPage(const std::string& templateText, const nlohmann::json& data);
/// makeViewerPage with the found template, written to `path` atomically.
void writeViewerPage(const nlohmann::json& data, const std::string& path);

}  // namespace handexo
