#include "handexo/viewer/ViewerPage.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "handexo/base/AtomicFile.h"
#include "handexo/base/Diagnostics.h"

namespace handexo {

namespace {

constexpr const char* kDataMarker = "__HANDEXO_VIEWER_DATA__";

std::string readText(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

}  // namespace

std::string findViewerTemplate() {
    namespace fs = std::filesystem;
    if (const char* env = std::getenv("HANDEXO_VIEWER_PAGE"); env && *env)
        return fs::exists(env) ? env : "";
    for (const char* p : {HANDEXO_BUILD_VIEWER_PAGE, HANDEXO_INSTALLED_VIEWER_PAGE})
        if (fs::exists(p)) return p;
    return "";
}

std::string requireViewerTemplate() {
    const std::string path = findViewerTemplate();
    if (path.empty())
        throw InputError(
            "the viewer page was not built (no " + std::string(HANDEXO_BUILD_VIEWER_PAGE) +
            "): install Node.js and npm (apt-get install nodejs npm), then reconfigure and build "
            "(cmake -S . -B build && cmake --build build --target handexo_viewer_page), or set "
            "HANDEXO_VIEWER_PAGE to a built page template");
    return path;
}

std::string makeViewerPage(const std::string& templateText, const nlohmann::json& data) {
    const std::size_t at = templateText.find(kDataMarker);
    if (at == std::string::npos)
        throw InputError("the viewer page template has no data marker " + std::string(kDataMarker) +
                         " (rebuild it: cmake --build build --target handexo_viewer_page)");
    std::string json = data.dump();
    // '<' only occurs inside JSON strings, where \u003c means the same
    std::string escaped;
    escaped.reserve(json.size());
    for (char c : json) {
        if (c == '<')
            escaped += "\\u003c";
        else
            escaped += c;
    }
    std::string page = templateText;
    page.replace(at, std::string(kDataMarker).size(), escaped);
    return page;
}

void writeViewerPage(const nlohmann::json& data, const std::string& path) {
    const std::string page = makeViewerPage(readText(requireViewerTemplate()), data);
    const auto parent = std::filesystem::path(path).parent_path();
    if (!parent.empty()) std::filesystem::create_directories(parent);
    writeFileAtomically(path, page);
}

}  // namespace handexo
