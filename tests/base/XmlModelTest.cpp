// Every class of bad input is reported as FILE:LINE: error: COMPONENT 'NAME': message.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/CoreTestUtil.h"
#include "handexo/base/InputFile.h"
#include "handexo/base/XmlModel.h"
#include "handexo/core/Body.h"

using namespace handexo;
namespace fs = std::filesystem;

namespace {

const char* kBody = "<Body name=\"b\" mass=\"1\" inertia=\"1 1 1 0 0 0\"/>";

// reading (and, when it reads, building) the elements; the InputError's text
std::string errorsOf(const std::string& elements) {
    const auto r = test::coreRegistry();
    return test::inputErrorOf(
        [&] { Model m(readModelString(test::modelXml(elements), r, "m.xml"), r); });
}

fs::path writeFile(const fs::path& path, const std::string& text) {
    fs::create_directories(path.parent_path());
    std::ofstream(path) << text;
    return path;
}

}  // namespace

TEST(XmlModel, MalformedXml) {
    const auto r = test::coreRegistry();
    const std::string message = test::inputErrorOf([&] {
        readModelString("<handexo version=\"1\">\n<Body name=\"b\" mass=\"1\">\n</handexo>\n", r,
                        "m.xml");
    });
    // tinyxml2 reports the line of the element left open
    EXPECT_EQ(message,
              "m.xml:2: error: malformed XML: XML_ERROR_MISMATCHED_ELEMENT (XMLElement name=Body)");
}

TEST(XmlModel, RootAndVersion) {
    const auto r = test::coreRegistry();
    EXPECT_EQ(test::inputErrorOf([&] { readModelString("<model/>", r, "m.xml"); }),
              "m.xml:1: error: the root element must be <handexo version=\"1\">");
    EXPECT_EQ(test::inputErrorOf([&] { readModelString("<handexo/>", r, "m.xml"); }),
              "m.xml:1: error: handexo: missing required attribute 'version' (this build reads "
              "version 1)");
    EXPECT_EQ(test::inputErrorOf([&] { readModelString("<handexo version=\"2\"/>", r, "m.xml"); }),
              "m.xml:1: error: handexo: unsupported file version '2' (this build reads version 1)");
}

TEST(XmlModel, UnknownElementSuggestsTheClosestType) {
    EXPECT_EQ(errorsOf("<Bdy name=\"b\" mass=\"1\"/>"),
              "m.xml:2: error: Bdy 'b': unknown element <Bdy>; did you mean <Body>?");
}

TEST(XmlModel, UnknownAttributeSuggestsTheClosestAttribute) {
    EXPECT_EQ(errorsOf("<Body name=\"b\" mas=\"1\"/>"),
              "m.xml:2: error: Body 'b': unknown attribute 'mas'; did you mean 'mass'?\n"
              "m.xml:2: error: Body 'b': missing required attribute 'mass'");
}

TEST(XmlModel, MissingRequiredAttributes) {
    EXPECT_EQ(errorsOf("<Body mass=\"1\"/>"),
              "m.xml:2: error: Body: missing required attribute 'name'");
    EXPECT_EQ(errorsOf("<Body name=\"b\"/>"),
              "m.xml:2: error: Body 'b': missing required attribute 'mass'");
}

TEST(XmlModel, NonNumericAndNonFiniteNumbers) {
    EXPECT_EQ(errorsOf("<Body name=\"b\" mass=\"heavy\"/>"),
              "m.xml:2: error: Body 'b': mass 'heavy' is not a number");
    EXPECT_EQ(errorsOf("<Body name=\"b\" mass=\"1\" center_of_mass=\"0 nan 0\"/>"),
              "m.xml:2: error: Body 'b': center_of_mass 'nan' is not a finite number");
}

TEST(XmlModel, ValuesOutOfBounds) {
    EXPECT_EQ(errorsOf("<Body name=\"b\" mass=\"-0.1\"/>"),
              "m.xml:2: error: Body 'b': mass must be 0 or in [1e-09, 10000] kg (got -0.1)");
    EXPECT_EQ(errorsOf("<Body name=\"b\" mass=\"1\" inertia=\"1 1 -1 0 0 0\"/>\n"
                       "<WeldJoint name=\"w\" parent=\"ground\" child=\"b\"/>")
                  .rfind("m.xml:2: error: Body 'b': inertia must be positive definite", 0),
              0u);
    EXPECT_EQ(errorsOf(std::string(kBody) +
                       "\n<PinJoint name=\"j\" parent=\"ground\" child=\"b\" axis=\"0 0 0\"/>"),
              "m.xml:3: error: PinJoint 'j': axis must be a non-zero direction (got a zero-length "
              "axis)");
}

TEST(XmlModel, DanglingReference) {
    EXPECT_EQ(
        errorsOf(std::string(kBody) + "\n<PinJoint name=\"j\" parent=\"grund\" child=\"b\"/>"),
        "m.xml:3: error: PinJoint 'j': parent 'grund' names no Body; did you mean 'ground'?");
}

TEST(XmlModel, DuplicateNames) {
    EXPECT_EQ(errorsOf(std::string(kBody) + "\n" + kBody),
              "m.xml:3: error: Body 'b': duplicate name (first defined at m.xml:2)");
}

TEST(XmlModel, AngleInRadiansAndDegreesAtOnce) {
    EXPECT_EQ(errorsOf(std::string(kBody) + "\n<PinJoint name=\"j\" parent=\"ground\" child=\"b\" "
                                            "default_value=\"0.1\" default_value_deg=\"5\"/>"),
              "m.xml:3: error: PinJoint 'j': 'default_value' is given twice (in rad and in deg)");
}

TEST(XmlModel, SeveralProblemsAreReportedTogether) {
    const std::string message = errorsOf(
        "<Body name=\"a\" mass=\"x\"/>\n<Body name=\"b\" mass=\"-1\"/>\n<Bdy name=\"c\"/>");
    EXPECT_NE(message.find("m.xml:2:"), std::string::npos);
    EXPECT_NE(message.find("m.xml:3:"), std::string::npos);
    EXPECT_NE(message.find("m.xml:4:"), std::string::npos);
}

TEST(XmlModel, IncludesReadOtherFilesRelativeToTheIncludingFile) {
    const fs::path dir = fs::temp_directory_path() / "handexo_xml_include";
    writeFile(dir / "parts" / "body.xml", test::modelXml(kBody));
    const fs::path top = writeFile(
        dir / "top.xml", test::modelXml("<include file=\"parts/body.xml\"/>\n"
                                        "<WeldJoint name=\"w\" parent=\"ground\" child=\"b\"/>"));
    const auto r = test::coreRegistry();
    const ModelSpec spec = readModelFile(top, r);
    ASSERT_EQ(spec.size(), 2u);
    EXPECT_EQ(spec.at(0).name, "b");
    EXPECT_EQ(spec.at(0).where.file, (dir / "parts" / "body.xml").string());
    EXPECT_EQ(spec.at(0).where.line, 2);
    Model m(spec, r);
    EXPECT_EQ(m.componentsOf<Body>().size(), 1u);
}

TEST(XmlModel, IncludeCycleAndMissingInclude) {
    const fs::path dir = fs::temp_directory_path() / "handexo_xml_cycle";
    writeFile(dir / "a.xml", test::modelXml("<include file=\"b.xml\"/>"));
    writeFile(dir / "b.xml", test::modelXml("\n<include file=\"a.xml\"/>"));
    const auto r = test::coreRegistry();
    EXPECT_EQ(test::inputErrorOf([&] { readModelFile(dir / "a.xml", r); }),
              (dir / "b.xml").string() + ":3: error: include: include cycle: '" +
                  (dir / "a.xml").string() + "' is already being read");
    writeFile(dir / "c.xml", test::modelXml("<include file=\"missing.xml\"/>"));
    EXPECT_EQ(test::inputErrorOf([&] { readModelFile(dir / "c.xml", r); }),
              (dir / "c.xml").string() + ":2: error: include: included file '" +
                  (dir / "missing.xml").string() + "' cannot be opened: No such file or directory");
    EXPECT_EQ(test::inputErrorOf([&] { readModelFile(dir / "none.xml", r); }),
              (dir / "none.xml").string() + ": error: model file '" + (dir / "none.xml").string() +
                  "' cannot be opened: No such file or directory");
}

TEST(XmlModel, IncludesThatAreNoFilesOrTooLargeOrTooDeepNameTheIncludingLine) {
    const fs::path dir = fs::temp_directory_path() / "handexo_xml_limits";
    const auto r = test::coreRegistry();
    writeFile(dir / "zero.xml", test::modelXml("\n<include file=\"/dev/zero\"/>"));
    EXPECT_EQ(test::inputErrorOf([&] { readModelFile(dir / "zero.xml", r); }),
              (dir / "zero.xml").string() +
                  ":3: error: include: included file '/dev/zero' is not a regular file (a "
                  "device, pipe or socket)");
    writeFile(dir / "folder.xml", test::modelXml("<include file=\".\"/>"));
    EXPECT_EQ(test::inputErrorOf([&] { readModelFile(dir / "folder.xml", r); }),
              (dir / "folder.xml").string() + ":2: error: include: included file '" + dir.string() +
                  "' is a directory, not a file");
    // a chain of includes one deeper than the limit
    const ReadLimits saved = readLimits();
    ReadLimits shallow = saved;
    shallow.maxIncludeDepth = 3;
    shallow.maxModelBytes = 200;
    for (int i = 0; i < 5; ++i)
        writeFile(dir / ("chain" + std::to_string(i) + ".xml"),
                  test::modelXml("<include file=\"chain" + std::to_string(i + 1) + ".xml\"/>"));
    writeFile(dir / "chain5.xml", test::modelXml(""));
    writeFile(dir / "big.xml", test::modelXml(std::string(300, ' ')));
    writeFile(dir / "includes_big.xml", test::modelXml("<include file=\"big.xml\"/>"));
    setReadLimits(shallow);
    const std::string deep = test::inputErrorOf([&] { readModelFile(dir / "chain0.xml", r); });
    const std::string big = test::inputErrorOf([&] { readModelFile(dir / "includes_big.xml", r); });
    setReadLimits(saved);
    EXPECT_EQ(deep, (dir / "chain3.xml").string() +
                        ":2: error: include: includes nest deeper than 3 files "
                        "(HANDEXO_MAX_INCLUDE_DEPTH); not reading '" +
                        (dir / "chain4.xml").string() + "'");
    EXPECT_EQ(big, (dir / "includes_big.xml").string() + ":2: error: include: included file '" +
                       (dir / "big.xml").string() +
                       "' is 334 bytes, more than the limit of 200 (HANDEXO_MAX_MODEL_BYTES)");
}

TEST(XmlModel, SetChangesAComponentDefinedAbove) {
    const fs::path dir = fs::temp_directory_path() / "handexo_xml_set";
    writeFile(dir / "overlay.xml",
              test::modelXml("<set parameter=\"b.mass\" value=\"2.5\"/>\n"
                             "<set parameter=\"w.orientation_in_parent_deg\" value=\"0 0 90\"/>"));
    const fs::path top = writeFile(
        dir / "top.xml", test::modelXml(std::string(kBody) +
                                        "\n<WeldJoint name=\"w\" parent=\"ground\" child=\"b\"/>\n"
                                        "<include file=\"overlay.xml\"/>"));
    const auto r = test::coreRegistry();
    const ModelSpec spec = readModelFile(top, r);
    ASSERT_EQ(spec.size(), 2u);
    const auto& mass = *r.get("Body").attributes->find("mass");
    EXPECT_EQ(mass.numbers(spec.at(0))[0], 2.5);
    const auto& orientation = *r.get("WeldJoint").attributes->find("orientation_in_parent");
    EXPECT_NEAR(orientation.numbers(spec.at(1))[2], M_PI / 2, 1e-15);
    // the written file is flat: the set is applied
    const ModelSpec back = readModelString(writeModelXml(spec, r), r);
    EXPECT_TRUE(sameSpec(r, spec.at(0), back.at(0)));
}

TEST(XmlModel, SetErrorsNameTheSetsLine) {
    EXPECT_EQ(errorsOf("<set parameter=\"b.mass\" value=\"1\"/>\n" + std::string(kBody)),
              "m.xml:2: error: set: parameter 'b.mass': no component 'b' is defined above this "
              "line");
    EXPECT_EQ(
        errorsOf(std::string(kBody) + "\n<set parameter=\"b.mass\" value=\"-1\"/>"),
        "m.xml:3: error: Body 'b': <set parameter=\"b.mass\">: mass must be 0 or in [1e-09, 10000] kg (got -1)");
    EXPECT_EQ(errorsOf(std::string(kBody) + "\n<set parameter=\"b.mas\" value=\"1\"/>"),
              "m.xml:3: error: Body 'b': <set parameter=\"b.mas\">: has no attribute 'mas'; did "
              "you mean 'mass'?");
    EXPECT_EQ(errorsOf(std::string(kBody) + "\n<set parameter=\"mass\" value=\"1\"/>"),
              "m.xml:3: error: set: parameter 'mass': expected COMPONENT.ATTRIBUTE");
    EXPECT_EQ(errorsOf(std::string(kBody) + "\n<set parameter=\"b.mass\"/>"),
              "m.xml:3: error: set: missing required attribute 'value'");
}

TEST(XmlModel, WrittenFilesReadBackAndWriteAtomically) {
    const auto r = test::coreRegistry();
    const ModelSpec spec = readModelFile(std::string(HANDEXO_MODELS_DIR) + "/pendulum.xml", r);
    const fs::path out = fs::temp_directory_path() / "handexo_written_pendulum.xml";
    writeModelFile(spec, r, out);
    const ModelSpec back = readModelFile(out, r);
    ASSERT_EQ(back.size(), spec.size());
    for (std::size_t i = 0; i < spec.size(); ++i) EXPECT_TRUE(sameSpec(r, spec.at(i), back.at(i)));
}

namespace {

// a setting whose <Stop> and <Turn> children fill one list, as a path's points do
struct LegSpec : Record {
    enum Kind { Stop, Turn };
    Kind kind = Stop;
    double at = 0;
};
struct RouteSpec : SpecOf<RouteSpec> {
    static constexpr const char* kTypeName = "Route";
    std::vector<LegSpec> legs;
};
class Route : public SettingOf<RouteSpec> {
    using SettingOf::SettingOf;
};

Registry routeRegistry() {
    auto legs = AttributeTable::forRecord<LegSpec>();
    legs->real("at", &LegSpec::at).unit("m").bounds(Bounds::nonNegative()).doc("where");
    auto t = AttributeTable::forRecord<RouteSpec>();
    t->children<RouteSpec, LegSpec>("Stop", &RouteSpec::legs, &LegSpec::kind, LegSpec::Stop, legs,
                                    "a stop");
    t->children<RouteSpec, LegSpec>("Turn", &RouteSpec::legs, &LegSpec::kind, LegSpec::Turn, legs,
                                    "a turn");
    Registry r = test::coreRegistry();
    r.add<RouteSpec, Route>("legs of two kinds", t);
    return r;
}

}  // namespace

TEST(XmlModel, ChildrenOfSeveralTagsInOneListKeepTheFileOrder) {
    const Registry r = routeRegistry();
    const ModelSpec spec = readModelString(test::modelXml(R"(<Route name="r">
  <Stop at="1"/><Turn at="2"/><Stop at="3"/>
  <Turn at="4"/>
</Route>)"),
                                           r, "m.xml");
    const auto& legs = spec.findAs<RouteSpec>("r")->legs;
    ASSERT_EQ(legs.size(), 4u);
    const std::vector<LegSpec::Kind> kinds{LegSpec::Stop, LegSpec::Turn, LegSpec::Stop,
                                           LegSpec::Turn};
    for (std::size_t i = 0; i < legs.size(); ++i) {
        EXPECT_EQ(legs[i].kind, kinds[i]) << i;
        EXPECT_EQ(legs[i].at, double(i + 1)) << i;
    }
    // written in the same order, each under its own tag, and read back the same
    const std::string xml = writeModelXml(spec, r);
    EXPECT_NE(xml.find("<Stop at=\"1\"/>\n        <Turn at=\"2\"/>\n        <Stop at=\"3\"/>"),
              std::string::npos)
        << xml;
    const ModelSpec back = readModelString(xml, r, "back.xml");
    EXPECT_TRUE(sameSpec(r, spec.at(spec.size() - 1), back.at(back.size() - 1)));
    RouteSpec other = *spec.findAs<RouteSpec>("r");
    other.legs[1].kind = LegSpec::Stop;
    EXPECT_FALSE(sameSpec(r, spec.at(spec.size() - 1), other));
    // each element's bounds are checked with its own tag's table
    const std::string message = test::inputErrorOf([&] {
        Model m(readModelString(
                    test::modelXml(R"(<Route name="r"><Stop at="1"/><Turn at="-2"/></Route>)"), r,
                    "m.xml"),
                r);
    });
    EXPECT_EQ(message, "m.xml:2: error: Route 'r': at must be >= 0 m (got -2)");
}

// an include of a registered format other than handexo's is read by that format, in place, and
// its warnings reach the spec (the .osim format: tests/osimtranslate/OsimIncludeTest.cpp)
TEST(XmlModel, AnIncludeOfAnotherFormatIsReadByThatFormat) {
    auto r = test::coreRegistry();
    r.addIncludeFormat({".fake", "a test format", [](const std::string& path) {
                            ModelSpec s;
                            BodySpec b;
                            b.name = "from_fake";
                            b.mass = 1;
                            b.inertia = {1, 1, 1, 0, 0, 0};
                            b.where = {path, 7};
                            s.add(b);
                            s.warnings.push_back(path + ":7: warning: a note");
                            return s;
                        }});
    const fs::path dir = fs::temp_directory_path() / "handexo_include_format";
    writeFile(dir / "other.FAKE", "anything");
    const fs::path top = writeFile(dir / "top.xml", test::modelXml("<include file=\"other.FAKE\"/>"));
    const ModelSpec spec = readModelFile(top.string(), r);
    ASSERT_TRUE(spec.find("from_fake"));
    EXPECT_EQ(spec.find("from_fake")->where.line, 7);
    ASSERT_EQ(spec.warnings.size(), 1u);
    EXPECT_NE(spec.warnings[0].find("other.FAKE:7: warning"), std::string::npos);
    EXPECT_THROW(r.addIncludeFormat({".FAKE", "", nullptr}), std::logic_error);
}
