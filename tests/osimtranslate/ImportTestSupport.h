#pragma once
// What the translation's tests share: a registry of core's and muscles' types with the .osim
// include format, an .osim document around some elements, importing and building it, and
// coordinates and muscle paths of the built model.

#include <Simbody.h>
#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "TestSupport.h"
#include "handexo/base/Registry.h"
#include "handexo/core/CoreTypes.h"
#include "handexo/core/Model.h"
#include "handexo/core/SystemBuilder.h"
#include "handexo/muscles/Muscle.h"
#include "handexo/muscles/MuscleTypes.h"
#include "handexo/opensim/ReadOsim.h"
#include "handexo/osimtranslate/ImportOsim.h"
#include "handexo/osimtranslate/OsimInclude.h"
#include "opensim/OsimTestSupport.h"

namespace handexo::test {

inline const Registry& importRegistry() {
    static const Registry r = [] {
        Registry reg;
        registerCoreTypes(reg);
        registerMuscleTypes(reg);
        registerOsimInclude(reg);
        return reg;
    }();
    return r;
}

/// An OpenSim 4 (40600) document with `bodies` in its BodySet, `joints` in its JointSet and
/// `forces` in its ForceSet.
inline std::string osim40600(const std::string& bodies, const std::string& joints,
                             const std::string& forces = "", const std::string& more = "") {
    return "<OpenSimDocument Version=\"40600\">\n<Model name=\"m\">\n<gravity>0 -9.8 0</gravity>\n"
           "<BodySet name=\"bodyset\"><objects>\n" +
           bodies + "\n</objects></BodySet>\n<JointSet name=\"jointset\"><objects>\n" + joints +
           "\n</objects></JointSet>\n<ForceSet name=\"forceset\"><objects>\n" + forces +
           "\n</objects></ForceSet>\n" + more + "</Model>\n</OpenSimDocument>\n";
}

/// `<Body name>` of 1 kg.
inline std::string osimBody(const std::string& name) {
    return "<Body name=\"" + name +
           "\"><mass>1</mass><mass_center>0 0 0</mass_center><inertia>0.01 0.01 0.01 0 0 "
           "0</inertia></Body>\n";
}

/// A joint of `type` from ground (F at `parentAt`) to `child` (M at its origin) with
/// `coordinates` (the Coordinate elements) and `inner` (a SpatialTransform, say).
inline std::string osimJoint(const std::string& type, const std::string& name,
                             const std::string& child, const std::string& coordinates,
                             const std::string& parentAt = "0 0 0", const std::string& inner = "") {
    return "<" + type + " name=\"" + name +
           "\"><socket_parent_frame>ground_offset</socket_parent_frame>"
           "<socket_child_frame>child_offset</socket_child_frame><coordinates>" +
           coordinates +
           "</coordinates><frames><PhysicalOffsetFrame name=\"ground_offset\"><socket_parent>/"
           "ground</socket_parent><translation>" +
           parentAt +
           "</translation><orientation>0 0 0</orientation></PhysicalOffsetFrame>"
           "<PhysicalOffsetFrame name=\"child_offset\"><socket_parent>/bodyset/" +
           child +
           "</socket_parent><translation>0 0 0</translation><orientation>0 0 "
           "0</orientation></PhysicalOffsetFrame></frames>" +
           inner + "</" + type + ">\n";
}

inline std::string osimCoordinate(const std::string& name, const std::string& range = "-3 3") {
    return "<Coordinate name=\"" + name + "\"><range>" + range + "</range></Coordinate>";
}

inline ImportedModel importText(const std::string& osim) {
    return importOsim(readOsimString(osim, "m.osim"));
}

/// The imported model, built.
inline std::unique_ptr<Model> buildImported(const ImportedModel& imported) {
    return std::make_unique<Model>(imported.spec, importRegistry());
}

inline void setQ(const Model& model, SimTK::State& s, const std::string& name, double value) {
    s.updQ()[model.built().qIndex(s, name)] = value;
}

/// p_G of `station` (in body `body`'s frame) at `state` (realized to Position).
inline SimTK::Vec3 stationInGround(const Model& model, const SimTK::State& state,
                                   const std::string& body, const SimTK::Vec3& station) {
    const SimTK::MobilizedBody& b = model.matter().getMobilizedBody(model.built().bodyIndex(body));
    return b.findStationLocationInGround(state, station);
}

/// The number of notes of `kind`.
inline std::size_t countNotes(const ImportedModel& m, TranslationNoteKind kind) {
    return notesOf(m.notes, kind).size();
}

}  // namespace handexo::test
