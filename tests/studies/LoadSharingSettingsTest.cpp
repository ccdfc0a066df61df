#include <gtest/gtest.h>

#include "StudyTestUtil.h"
#include "handexo/studies/LoadSharingSettings.h"

using namespace handexo;

TEST(LoadSharingSettings, ReadsTheCoordinateList) {
    LoadSharingSettingsSpec s;
    s.coordinates = "  mcp_flexion\tpip_flexion  dip_flexion ";
    EXPECT_EQ(s.coordinateList(),
              (std::vector<std::string>{"mcp_flexion", "pip_flexion", "dip_flexion"}));
}

TEST(LoadSharingSettings, DirectSolverNeedsPTwoAndCoordinates) {
    const auto r = test::allTypes();
    const std::string xml =
        test::modelXml("<LoadSharing name=\"ls\" solver=\"direct\" p=\"3\" coordinates=\" \"/>");
    const std::string message =
        test::inputErrorOf([&] { Model m(readModelString(xml, r, "s.xml"), r); });
    EXPECT_NE(message.find("s.xml:2: error: LoadSharing 'ls': coordinates names no coordinate"),
              std::string::npos)
        << message;
    EXPECT_NE(message.find("solver=\"direct\" needs p = 2"), std::string::npos) << message;
}
