#include <gtest/gtest.h>

#include <cstdlib>

#include "TestSupport.h"
#include "handexo/viewer/Snapshot.h"

using namespace handexo;

TEST(Snapshot, FrameRangesAreCheckedAgainstTheRun) {
    EXPECT_EQ(parseFrameRange("0:1500:500", 1501, "--frames"),
              (std::vector<int>{0, 500, 1000, 1500}));
    EXPECT_EQ(parseFrameRange("3:5", 10, "--frames"), (std::vector<int>{3, 4, 5}));
    EXPECT_EQ(parseFrameRange("7", 10, "--frames"), (std::vector<int>{7}));
    EXPECT_NE(test::inputErrorOf([] {
                  parseFrameRange("0:1501:10", 1501, "--frames");
              }).find("--frames '0:1501:10': the run has frames 0 to 1500"),
              std::string::npos);
    for (const char* bad : {"a:b", "1:2:0", "5:1", "1:2:3:4", ""})
        EXPECT_NE(test::inputErrorOf([&] { parseFrameRange(bad, 10, "--frames"); }), "") << bad;
}

TEST(Snapshot, PngDataUrlsDecode) {
    // the eight bytes of the PNG signature and "ab"
    EXPECT_EQ(decodePngDataUrl("data:image/png;base64,iVBORw0KGgphYg=="),
              std::string("\x89PNG\r\n\x1a\nab", 10));
    EXPECT_NE(test::inputErrorOf([] {
                  decodePngDataUrl("data:image/jpeg;base64,AAAA");
              }).find("no PNG image"),
              std::string::npos);
    EXPECT_NE(test::inputErrorOf([] {
                  decodePngDataUrl("data:image/png;base64,YWJj");
              }).find("not a PNG"),
              std::string::npos);
}

TEST(Snapshot, ViewParametersAreEncodedForTheUrl) {
    SnapshotView v;
    v.background = "#102030";
    v.titles = {"closing (t = 0.375 s)", "opening & more"};
    v.range = {0, 0.3};
    EXPECT_EQ(viewParameters(v),
              "camera=fig12&colormap=classic&quantity=activation&background=%23102030&size="
              "1200x800&labels=1&controls=0&titles=closing%20%28t%20%3D%200.375%20s%29%7Copening%"
              "20%26%20more&range=0,0.3");
}

TEST(Snapshot, AMissingChromiumSaysWhatToInstall) {
    setenv("HANDEXO_CHROMIUM", "/nonexistent/chromium", 1);
    EXPECT_EQ(findChromium(), "");
    const std::string message = test::inputErrorOf([] { requireChromium(); });
    const std::string capture =
        test::inputErrorOf([] { capturePage("/tmp/none.html", "capture=grid", 100, 100); });
    unsetenv("HANDEXO_CHROMIUM");
    EXPECT_NE(message.find("apt-get install chromium"), std::string::npos) << message;
    EXPECT_EQ(capture, message);
}
