#include <gtest/gtest.h>

#include <cstdlib>
#include <nlohmann/json.hpp>

#include "TestSupport.h"
#include "handexo/viewer/ViewerPage.h"

using namespace handexo;

TEST(ViewerPage, TheDataGoesIntoItsElementWithNoWayOut) {
    const std::string page = makeViewerPage(
        "<script type=\"application/json\" id=\"handexo-data\">__HANDEXO_VIEWER_DATA__</script>",
        nlohmann::json{{"label", "</script><script>alert(1)</script>"}});
    EXPECT_EQ(page.find("</script><script>"), std::string::npos) << page;
    EXPECT_EQ(page,
              "<script type=\"application/json\" id=\"handexo-data\">{\"label\":\"\\u003c/script>"
              "\\u003cscript>alert(1)\\u003c/script>\"}</script>");
    // and it reads back as the same string
    const std::string json = page.substr(page.find('{'), page.rfind('}') - page.find('{') + 1);
    EXPECT_EQ(nlohmann::json::parse(json)["label"], "</script><script>alert(1)</script>");
}

TEST(ViewerPage, ATemplateWithoutItsMarkerIsRefused) {
    EXPECT_NE(test::inputErrorOf([] {
                  makeViewerPage("<html></html>", nlohmann::json::object());
              }).find("has no data marker"),
              std::string::npos);
}

TEST(ViewerPage, AMissingTemplateSaysWhatToInstall) {
    setenv("HANDEXO_VIEWER_PAGE", "/nonexistent/handexo-viewer.html", 1);
    EXPECT_EQ(findViewerTemplate(), "");
    const std::string message = test::inputErrorOf([] { requireViewerTemplate(); });
    unsetenv("HANDEXO_VIEWER_PAGE");
    EXPECT_NE(message.find("apt-get install nodejs npm"), std::string::npos) << message;
    EXPECT_NE(message.find("--target handexo_viewer_page"), std::string::npos) << message;
}
