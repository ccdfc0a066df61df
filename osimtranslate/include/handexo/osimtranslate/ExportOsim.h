#pragma once
/// \file
/// A handexo model as an OpenSim model (OsimModel, which writeOsim writes as a version 40600
/// file): the inverse of importOsim (ImportOsim.h), so that import(export(M)) gives M back for
/// every model importOsim makes.
///
/// \par Mapping (docs/opensim.md, "Export")
/// Each element importOsim makes goes back to the OpenSim element it came from. Besides: a
/// `<PinJoint>` whose axis is not z, a `<SliderJoint>` whose axis is not x and a
/// `<TwoAxisJoint>` other than x-then-y become CustomJoints with the same motion; a
/// `<DeGrooteMuscle>` a Millard2012EquilibriumMuscle (substituted); a `<Geometry>` other than a
/// mesh is display only; what has no OpenSim equivalent (the exoskeleton's gears, motor, ring
/// bushings and load cell, controllers, study elements, spring-dampers) is a TranslationNote of
/// kind LeftOut naming its element and line.

#include <vector>

#include "handexo/opensim/OsimModel.h"
#include "handexo/osimtranslate/TranslationNote.h"

namespace handexo {

class Model;

struct ExportedModel {
    OsimModel model;
    std::vector<TranslationNote> notes;  ///< at the handexo file's lines
};

/// The OpenSim model of the built handexo model `model` (its name: `name`).
ExportedModel exportOsim(const Model& model, const std::string& name);

}  // namespace handexo
