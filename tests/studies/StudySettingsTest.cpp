#include <gtest/gtest.h>

#include "StudyTestUtil.h"
#include "handexo/studies/StudySettings.h"

using namespace handexo;

TEST(StudySettings, RejectsAReportIntervalOrStepLongerThanItCan) {
    const auto r = test::allTypes();
    const std::string xml = test::modelXml(
        "<Study name=\"study\" duration=\"0.01\" report_interval=\"0.1\"/>\n"
        "<Study name=\"other\" report_interval=\"0.001\" fixed_step=\"0.01\"/>");
    const std::string message =
        test::inputErrorOf([&] { Model m(readModelString(xml, r, "s.xml"), r); });
    EXPECT_NE(
        message.find("s.xml:2: error: Study 'study': report_interval must not exceed duration"),
        std::string::npos)
        << message;
    EXPECT_NE(message.find("s.xml:3: error: Study 'other': fixed_step must not exceed "
                           "report_interval"),
              std::string::npos)
        << message;
}

TEST(StudySettings, NamesTheIntegratorChoices) {
    const auto r = test::allTypes();
    const std::string message = test::inputErrorOf([&] {
        readModelString(test::modelXml("<Study name=\"study\" integrator=\"euler\"/>"), r, "s.xml");
    });
    EXPECT_EQ(message.rfind("s.xml:2: error: Study 'study': integrator 'euler' is not one of: "
                            "cpodes rk_merson rk3",
                            0),
              0u)
        << message;
}
