#pragma once
/// \file
/// Everything the viewer draws fixed on a body: each body's `<Geometry>` or, when it has none, a
/// default shape, and the shapes of the devices (gears, rings, the load cell).
///
/// \par Defaults
/// - A body that a device part is (the carrier and the gears of a GearTrain, the ring body of a
///   RingBushing) is drawn as the box of its inertia: the uniform box of the body's mass with the
///   same principal moments, centred on its centre of mass along its principal axes (MuJoCo's
///   "inertia box").
/// - Any other body (a bone) is drawn as capsules between consecutive joint centres: from the
///   body's own joint centre to each joint centre and marker on it, of one radius chosen so that
///   their volume at 1100 kg/m^3 (soft tissue and bone) holds the body's mass. A bone with no
///   other point on it gets the box of its inertia.
/// - A massless body (an intermediate joint frame) is not drawn.
/// - A GearTrain draws each gear as a cylinder of its pitch radius on its pin axis: a mesh of
///   ratio r between axes a distance d apart has pitch radii d |r| / (1 + |r|) (driver) and
///   d / (1 + |r|) (driven); the width is half the radius.
/// - A RingBushing draws its ring as a torus at its ring frame, around the frame's x (the
///   phalanx's direction), 9 mm in radius.
/// - A LoadCell draws a 16 x 16 x 8 mm box in its sensor frame, thin along the sensor's z, on
///   the dorsal (-z) side of its ring.
///
/// \par Frames
/// B, the body frame; S, the shape's frame (Geometry.h: a capsule, cylinder or torus has its
/// axis along S's z).

#include <array>
#include <string>
#include <vector>

#include "handexo/base/Attribute.h"

namespace handexo {

class Model;

/// One shape fixed on a body.
struct SceneShape {
    std::string body;        ///< the body it is fixed on
    std::string shape;       ///< as GeometrySpec::shape
    std::string origin;      ///< what it draws, e.g. "Body 'hand'", "RingBushing 'r'"
    Vec3 position{0, 0, 0};  ///< p_Bo_So, m, in B
    std::array<double, 4> quaternion{0, 0, 0, 1};   ///< R_BS as (x, y, z, w), unit
    double radius = 0, length = 0, tubeRadius = 0;  ///< m
    Vec3 size{0, 0, 0}, radii{0, 0, 0};             ///< m
    std::string meshFile;                           ///< an absolute path (shape "mesh")
    Vec3 scale{1, 1, 1};
    Vec3 color{0.8, 0.8, 0.8};  ///< sRGB in [0, 1]
    double opacity = 1;
};

/// Every shape of `model`, bodies in model order, then the devices'.
std::vector<SceneShape> calcSceneShapes(const Model& model);

/// The uniform box with the mass and principal moments of `inertia` (kg m^2 about the centre of
/// mass, in B), centred on `centerOfMass` along the principal axes. Edge lengths a_i =
/// sqrt(6 (I_j + I_k - I_i) / m). Its size is all zero when the mass or the inertia is zero.
SceneShape inertiaBox(double mass, const Vec3& centerOfMass, const Inertia6& inertia);

}  // namespace handexo
