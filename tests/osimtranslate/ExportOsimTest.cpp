// handexo models as OpenSim models: import(export(M)) gives M back for imported models, the
// shipped hand keeps its paths through an .osim, and what OpenSim cannot hold is listed.

#include <cmath>

#include "ImportTestSupport.h"
#include "handexo/base/XmlModel.h"
#include "handexo/opensim/WriteOsim.h"
#include "handexo/osimtranslate/ExportOsim.h"
#include "opensim/OsimFixtures.h"

namespace handexo::test {
namespace {

// the differences between two records of one attribute table, numbers to a relative 1e-12
void compareRecords(const AttributeTable& table, const Record& a, const Record& b,
                    const std::string& at, std::vector<std::string>& out) {
    for (const Attribute& attribute : table.attributes()) {
        const std::vector<double> x = attribute.numbers(a), y = attribute.numbers(b);
        bool same =
            x.size() == y.size() && attribute.format(a).empty() == attribute.format(b).empty();
        if (x.empty()) same = attribute.format(a) == attribute.format(b);
        for (std::size_t k = 0; same && k < x.size(); ++k)
            same = std::abs(x[k] - y[k]) <= 1e-12 * std::max({1.0, std::abs(x[k]), std::abs(y[k])});
        if (!same)
            out.push_back(at + "." + attribute.name() + ": " + attribute.format(a) +
                          " != " + attribute.format(b));
    }
    for (const ChildList& list : table.childLists()) {
        if (list.size(a) != list.size(b)) {
            out.push_back(at + " <" + list.tag + ">: " + std::to_string(list.size(a)) +
                          " != " + std::to_string(list.size(b)));
            continue;
        }
        for (std::size_t i = 0; i < list.size(a); ++i)
            if (list.holds(a, i))
                compareRecords(*list.table, list.at(a, i), list.at(b, i),
                               at + " <" + list.tag + "> " + std::to_string(i), out);
    }
}

std::vector<std::string> differences(const ModelSpec& a, const ModelSpec& b) {
    std::vector<std::string> out;
    if (a.size() != b.size())
        out.push_back("sizes " + std::to_string(a.size()) + " != " + std::to_string(b.size()));
    for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i) {
        if (a.at(i).typeName() != b.at(i).typeName() || a.at(i).name != b.at(i).name) {
            out.push_back(a.at(i).typeName() + " '" + a.at(i).name + "' != " + b.at(i).typeName() +
                          " '" + b.at(i).name + "'");
            continue;
        }
        compareRecords(*importRegistry().get(a.at(i).typeName()).attributes, a.at(i), b.at(i),
                       a.at(i).name, out);
    }
    return out;
}

// import(export(model)), through the .osim text
ImportedModel roundTrip(const Model& model) {
    const ExportedModel exported = exportOsim(model, "m");
    return importOsim(readOsimString(writeOsimString(exported.model), "m.osim"));
}

std::string joined(const std::vector<std::string>& lines) {
    std::string s;
    for (const auto& l : lines) s += l + "\n";
    return s;
}

TEST(ExportOsim, AnImportedModelComesBack) {
    const ImportedModel a = importText(kSmallModel40600);
    auto model = buildImported(a);
    const ExportedModel exported = exportOsim(*model, "small_arm");
    EXPECT_EQ(notesOf(exported.notes, TranslationNoteKind::LeftOut).size(), 0u);
    const ImportedModel b = roundTrip(*model);
    EXPECT_EQ(joined(differences(a.spec, b.spec)), "");
}

TEST(ExportOsim, ReferenceModelsComeBack) {
    for (const char* file :
         {"arm26/arm26_v40000_myoconverter.osim", "arm26/arm26_v10901_core-ID.osim",
          "lee2015/2nd_Hand_Model_Mass.osim"}) {
        HANDEXO_REQUIRE_REFERENCE(file);
        const ImportedModel a = importOsimFile(referenceFile(file).string());
        auto model = buildImported(a);
        EXPECT_EQ(joined(differences(a.spec, roundTrip(*model).spec)), "") << file;
    }
}

// the shipped hand's pins and two-axis joints about general axes go out as CustomJoints: the
// same paths
TEST(ExportOsim, TheShippedHandKeepsItsPathsThroughAnOsim) {
    const Model hand(readModelFile(std::string(HANDEXO_MODELS_DIR) + "/hand.xml", importRegistry()),
                     importRegistry());
    const ExportedModel exported = exportOsim(hand, "hand");
    // the thumb's passive spring-dampers only (OpenSim's SpringGeneralizedForce, which OsimModel
    // does not hold yet)
    for (const TranslationNote& n : notesOf(exported.notes, TranslationNoteKind::LeftOut))
        EXPECT_EQ(n.element, "CoordinateSpringDamper") << n.str();
    EXPECT_GT(notesOf(exported.notes, TranslationNoteKind::DisplayOnly).size(), 0u);  // capsules
    const ImportedModel back =
        importOsim(readOsimString(writeOsimString(exported.model), "hand.osim"));
    auto again = buildImported(back);
    SimTK::State s1 = hand.initialState(), s2 = again->initialState();
    double worst = 0;
    for (double mcp : {0.0, 0.6, 1.2})
        for (double pip : {0.0, 0.9}) {
            for (auto* s : {&s1, &s2}) {
                const Model& m = s == &s1 ? hand : *again;
                setQ(m, *s, "mcp_flexion", mcp);
                setQ(m, *s, "mcp_abduction", 0.1);
                setQ(m, *s, "pip_flexion", pip);
                setQ(m, *s, "dip_flexion", 0.5 * pip);
                setQ(m, *s, "thumb_ip_flexion", 0.3);
                m.system().realize(*s, SimTK::Stage::Position);
            }
            for (const Muscle* m : hand.componentsOf<Muscle>()) {
                PathGeometry g1, g2;
                m->bindPath(hand).calcGeometry(s1, g1, false);
                again->findComponentAs<Muscle>(m->name())->bindPath(*again).calcGeometry(s2, g2,
                                                                                         false);
                worst = std::max(worst, std::abs(g1.length - g2.length));
                ASSERT_EQ(g1.momentArms.size(), g2.momentArms.size());
                for (std::size_t k = 0; k < g1.momentArms.size(); ++k)
                    worst = std::max(worst, std::abs(g1.momentArms[k] - g2.momentArms[k]));
            }
        }
    EXPECT_LT(worst, 1e-12);
}

TEST(ExportOsim, WhatOpenSimCannotHoldIsLeftOutAtItsLine) {
    const std::string xml = modelXml(
        "<Body name=\"b\" mass=\"1\" inertia=\"1e-3 1e-3 1e-3 0 0 0\"/>\n"
        "<PinJoint name=\"j\" parent=\"ground\" child=\"b\"/>\n"
        "<CoordinateSpringDamper name=\"spring\" coordinate=\"j\" stiffness=\"1\"/>");
    const Model model(readModelString(xml, importRegistry(), "exo.xml"), importRegistry());
    const ExportedModel exported = exportOsim(model, "m");
    const auto leftOut = notesOf(exported.notes, TranslationNoteKind::LeftOut);
    ASSERT_EQ(leftOut.size(), 1u);
    EXPECT_EQ(leftOut[0].str().rfind("exo.xml:4: warning: CoordinateSpringDamper 'spring': ", 0),
              0u)
        << leftOut[0].str();
}

}  // namespace
}  // namespace handexo::test
