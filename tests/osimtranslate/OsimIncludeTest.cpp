// <include file="X.osim"/>: an OpenSim model read through the translation inside a handexo
// model file, with components of the file's own added to it.

#include "ImportTestSupport.h"
#include "handexo/base/XmlModel.h"
#include "opensim/OsimFixtures.h"

namespace handexo::test {
namespace {

TEST(OsimInclude, AnOsimIncludeIsTranslatedInPlace) {
    const std::string osim = writeTempFile("handexo_osim_include", "arm.osim", kSmallModel40600);
    const std::string study = writeTempFile(
        "handexo_osim_include", "study.xml",
        modelXml("  <include file=\"arm.osim\"/>\n"
                 "  <Body name=\"cuff\" mass=\"0.1\" inertia=\"1e-5 1e-5 1e-5 0 0 0\"/>\n"
                 "  <WeldJoint name=\"cuff_weld\" parent=\"lower\" child=\"cuff\"/>"));
    const ModelSpec spec = readModelFile(study, importRegistry());
    EXPECT_TRUE(spec.find("elbow"));
    EXPECT_TRUE(spec.find("cuff"));
    EXPECT_EQ(spec.find("elbow")->where.file, osim);
    // the Schutte muscle's substitution, with the .osim's line
    ASSERT_FALSE(spec.warnings.empty());
    EXPECT_NE(spec.warnings.front().find("arm.osim:"), std::string::npos);
    const Model model(spec, importRegistry());
    EXPECT_TRUE(model.findComponent("cuff_weld"));
}

TEST(OsimInclude, AnOsimErrorNamesTheOsimFile) {
    writeTempFile("handexo_osim_include_bad", "bad.osim",
                  "<OpenSimDocument Version=\"40600\">\n<Model name=\"m\">\n<BodySet>\n");
    const std::string study = writeTempFile("handexo_osim_include_bad", "study.xml",
                                            modelXml("  <include file=\"bad.osim\"/>"));
    const std::string error = inputErrorOf([&] { readModelFile(study, importRegistry()); });
    EXPECT_NE(error.find("bad.osim"), std::string::npos) << error;
}

TEST(OsimInclude, AnOsimFileIsNoHandexoFileAtTheTop) {
    // only includes are translated: the top file must be handexo's
    const std::string osim = writeTempFile("handexo_osim_top", "arm.osim", kSmallModel40600);
    EXPECT_NE(inputErrorOf([&] { readModelFile(osim, importRegistry()); }), "");
}

}  // namespace
}  // namespace handexo::test
