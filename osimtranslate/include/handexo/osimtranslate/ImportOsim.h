#pragma once
/// \file
/// An OpenSim model (OsimModel, as readOsim reads any `.osim` version) as a handexo model: a
/// ModelSpec of core's and muscles' component types that handexo's reader and Model build.
///
/// \par Mapping (docs/opensim.md has the whole table and each difference)
/// | OpenSim | handexo |
/// |---|---|
/// | Body (mass properties; .obj/.stl meshes) | `<Body>`, `<Geometry shape="mesh">` |
/// | WrapSphere, WrapCylinder, WrapEllipsoid, WrapTorus | the same element on its body |
/// | WeldJoint, BallJoint, GimbalJoint, PlanarJoint, FreeJoint, CustomJoint | the same element |
/// | PinJoint (about F's z) | `<PinJoint axis="0 0 1">` |
/// | SliderJoint (along F's x) | `<SliderJoint axis="1 0 0">` |
/// | UniversalJoint (about x, then the new y) | `<TwoAxisJoint>`, axes x then y |
/// | Coordinate (default value and speed, range, locked, clamped) | the joint's coordinate |
/// | CoordinateCouplerConstraint (one independent coordinate) | the same element |
/// | CoordinateLimitForce (degrees for a rotational coordinate) | the same element, SI |
/// | Thelen2003Muscle | `<HillMuscle>` |
/// | Schutte1993Muscle, Delp1990Muscle | `<HillMuscle>` (Thelen curves): Substituted |
/// | Millard2012EquilibriumMuscle | `<DeGrooteMuscle>`: Substituted |
/// | PathPoint, ConditionalPathPoint, MovingPathPoint, PathWrap | the same children of the muscle |
/// | Marker | `<Marker>` |
/// | gravity | `<Gravity name="gravity">` |
/// Everything else OpenSim uses (the reader's Unsupported omissions, and what the translation
/// cannot hold: a coupler of several coordinates, a prescribed coordinate, a disabled force, a
/// .vtp mesh, ...) is a TranslationNote of kind LeftOut.

#include <string>
#include <vector>

#include "handexo/base/ModelSpec.h"
#include "handexo/opensim/OsimModel.h"
#include "handexo/osimtranslate/TranslationNote.h"

namespace handexo {

struct ImportOsimOptions {
    /// OpenSim's `<defaults>` written under a renamed type are applied (ReadOsim.h); only for
    /// importOsimFile
    bool applyRenamedDefaults = false;
};

struct ImportedModel {
    ModelSpec spec;
    std::vector<TranslationNote> notes;  ///< in file order, the reader's omissions first
};

/// The handexo model of `model` (mesh files as absolute paths). Throws InputError (at the .osim
/// line) for what cannot be translated at all (a function handexo cannot evaluate in a joint, say).
ImportedModel importOsim(const OsimModel& model, const ImportOsimOptions& options = {});

/// readOsim then importOsim.
ImportedModel importOsimFile(const std::string& path, const ImportOsimOptions& options = {});

}  // namespace handexo
