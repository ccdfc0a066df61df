// The plugin loader's own behaviour: the HANDEXO_PLUGINS list and refusals by message (the
// command-line tests load real plugins).

#include <gtest/gtest.h>

#include "handexo/base/Diagnostics.h"
#include "handexo/base/Plugin.h"
#include "handexo/base/Registry.h"

namespace handexo {
namespace {

TEST(Plugin, ListIsColonSeparatedWithEmptyEntriesSkipped) {
    EXPECT_EQ(splitPluginList(""), std::vector<std::string>{});
    EXPECT_EQ(splitPluginList("a.so"), std::vector<std::string>{"a.so"});
    EXPECT_EQ(splitPluginList(":a.so::/x/b.so:"), (std::vector<std::string>{"a.so", "/x/b.so"}));
}

TEST(Plugin, MissingFileAndMissingEntryPointAreInputErrors) {
    Registry r;
    try {
        loadPlugin("/nonexistent/libplugin.so", r);
        FAIL() << "loaded a missing file";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("plugin /nonexistent/libplugin.so: cannot be loaded"),
                  std::string::npos)
            << e.what();
    }
    try {
        loadPlugin("libm.so.6", r);  // a shared library, but no plugin
        FAIL() << "loaded a library without entry points";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("has no entry point handexo_plugin_version"),
                  std::string::npos)
            << e.what();
    }
    EXPECT_TRUE(r.tags().empty());
}

}  // namespace
}  // namespace handexo
