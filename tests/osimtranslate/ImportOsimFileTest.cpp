// `handexo import`'s library call: the file it writes reads and builds; its warnings name the
// .osim's lines; --strict refuses what is left out and writes nothing.

#include <filesystem>
#include <sstream>

#include "ImportTestSupport.h"
#include "handexo/base/XmlModel.h"
#include "handexo/osimtranslate/ImportOsimFile.h"
#include "opensim/OsimFixtures.h"

namespace handexo::test {
namespace {

namespace fs = std::filesystem;

// the small model with a force handexo has no element for
std::string withActuator() {
    std::string text = kSmallModel40600;
    const std::string actuator =
        "<CoordinateActuator name=\"drive\"><coordinate>elbow_flex</coordinate>"
        "<optimal_force>10</optimal_force></CoordinateActuator>\n";
    text.insert(text.rfind("</objects>", text.find("</ForceSet>")), actuator);
    return text;
}

ImportOsimFileOptions optionsFor(const std::string& osim, const std::string& folder) {
    ImportOsimFileOptions o;
    o.input = writeTempFile(folder, "small.osim", osim);
    o.output = (fs::path(o.input).parent_path() / "small.xml").string();
    fs::remove(o.output);
    return o;
}

TEST(ImportOsimFile, WritesAModelThatReadsAndBuilds) {
    const ImportOsimFileOptions o = optionsFor(kSmallModel40600, "handexo_import_writes");
    std::ostringstream warnings;
    importOsimToFile(o, importRegistry(), warnings);
    ASSERT_TRUE(fs::exists(o.output));
    const Model model(readModelFile(o.output, importRegistry()), importRegistry());
    for (const char* name : {"upper", "lower", "tip", "shoulder", "elbow", "flexor", "cyl"})
        EXPECT_TRUE(model.findComponent(name)) << name;
    // the Schutte muscle is a substitution, said with the .osim's line
    EXPECT_NE(warnings.str().find("small.osim:"), std::string::npos) << warnings.str();
    EXPECT_NE(warnings.str().find("<HillMuscle>"), std::string::npos) << warnings.str();
}

TEST(ImportOsimFile, WarnsOfWhatIsLeftOutAtItsLine) {
    const ImportOsimFileOptions o = optionsFor(withActuator(), "handexo_import_warns");
    std::ostringstream warnings;
    importOsimToFile(o, importRegistry(), warnings);
    EXPECT_TRUE(fs::exists(o.output));
    EXPECT_NE(warnings.str().find("warning: CoordinateActuator 'drive'"), std::string::npos)
        << warnings.str();
}

TEST(ImportOsimFile, StrictRefusesWhatIsLeftOutAndWritesNothing) {
    ImportOsimFileOptions o = optionsFor(withActuator(), "handexo_import_strict");
    o.strict = true;
    std::ostringstream warnings;
    const std::string error =
        inputErrorOf([&] { importOsimToFile(o, importRegistry(), warnings); });
    EXPECT_NE(error.find("small.osim:"), std::string::npos) << error;
    EXPECT_NE(error.find("error: CoordinateActuator 'drive'"), std::string::npos) << error;
    EXPECT_FALSE(fs::exists(o.output));
}

TEST(ImportOsimFile, StrictAcceptsAModelWithNothingLeftOut) {
    ImportOsimFileOptions o = optionsFor(kSmallModel40600, "handexo_import_strict_ok");
    o.strict = true;
    std::ostringstream warnings;
    EXPECT_NO_THROW(importOsimToFile(o, importRegistry(), warnings)) << warnings.str();
    EXPECT_TRUE(fs::exists(o.output));
}

TEST(ImportOsimFile, AMalformedFileIsAnErrorAtItsLine) {
    const ImportOsimFileOptions o =
        optionsFor("<OpenSimDocument Version=\"40600\">\n<Model name=\"m\">\n<BodySet>\n",
                   "handexo_import_malformed");
    std::ostringstream warnings;
    const std::string error =
        inputErrorOf([&] { importOsimToFile(o, importRegistry(), warnings); });
    EXPECT_NE(error.find("small.osim"), std::string::npos) << error;
    EXPECT_FALSE(fs::exists(o.output));
}

}  // namespace
}  // namespace handexo::test
