#pragma once
/// \file
/// What a body looks like: `<Geometry>` children of `<Body>`, drawn by the viewer (`handexo
/// view`, `handexo snapshot`) and never part of the dynamics.
///
/// \par XML
/// \code{.xml}
/// <Body name="proximal_phalanx" mass="0.0155" ...>
///   <Geometry shape="capsule" from="0 0 0" to="0.0075 -0.0413 0.0073" radius="0.0045"
///             color="0.93 0.89 0.80"/>
///   <Geometry shape="mesh" file="meshes/proxph2.stl" scale="0.001 0.001 0.001"/>
/// </Body>
/// \endcode
///
/// \par Frames
/// B, the body frame; S, the shape's own frame, at `location` in B with orientation
/// `orientation` (body-fixed x-y-z angles, R_BS). A capsule or cylinder runs along S's z axis,
/// centred on S's origin; a torus lies in S's x-y plane around S's z axis (the axis a finger
/// passes along); a box and an ellipsoid have their edges and semi-axes along S's axes; a mesh's
/// vertices are given in S (times `scale`). For a capsule or cylinder, `from` and `to` (two
/// different points in B) give the axis instead: S's origin is their midpoint, S's z points from
/// `from` to `to`, and the length is their distance.
///
/// \par Shapes and their sizes (SI: m)
/// sphere: radius. capsule: radius, length (between the centres of its end caps). cylinder:
/// radius, length. box: size (edge lengths x y z). ellipsoid: radii (semi-axes x y z). torus:
/// radius (of the centre line), tube_radius. mesh: file (Wavefront .obj or STL, ASCII or binary,
/// relative to the model file that holds the element), scale.
///
/// \par Default
/// A body without `<Geometry>` is drawn with a default shape (the viewer's SceneShapes.h).

#include <string>
#include <vector>

#include "handexo/base/Attribute.h"

namespace handexo {

class ModelSpec;

/// One `<Geometry>` child of a `<Body>`.
struct GeometrySpec : Record {
    std::string shape;          ///< sphere | capsule | cylinder | box | ellipsoid | torus | mesh
    Vec3 location{0, 0, 0};     ///< p_Bo_So, m, in B
    Vec3 orientation{0, 0, 0};  ///< R_BS, body-fixed x-y-z angles, rad
    Vec3 from{0, 0, 0};         ///< capsule, cylinder: one end of the axis, m, in B
    Vec3 to{0, 0, 0};           ///< the other end; from == to: location/orientation/length
    double radius = 0;          ///< m
    double length = 0;          ///< m
    double tube_radius = 0;     ///< m (torus)
    Vec3 size{0, 0, 0};         ///< m, box edge lengths along S's x y z
    Vec3 radii{0, 0, 0};        ///< m, ellipsoid semi-axes along S's x y z
    std::string file;           ///< mesh file (.obj, .stl), relative to the model file
    Vec3 scale{1, 1, 1};        ///< mesh: metres per file unit along S's x y z (0.001: mm)
    Vec3 color{0.8, 0.8, 0.8};  ///< sRGB, each in [0, 1]
    double opacity = 1;         ///< in (0, 1]; 1 is opaque

    /// True when `from` and `to` give a capsule's or cylinder's axis.
    bool hasEnds() const { return from != to; }
};

/// The shapes a `<Geometry>` may name.
const std::vector<std::string>& geometryShapes();

/// The attribute table of `<Geometry>` (Body::attributes adds it as a child list).
std::shared_ptr<const AttributeTable> geometryAttributes();

/// What is wrong with `g` (sizes missing or out of range for its shape, sizes that its shape does
/// not take, a mesh file that cannot be read or has another extension), one message each; empty
/// when it is fine.
std::vector<std::string> geometryProblems(const GeometrySpec& g);

/// The mesh file of `g` as a path: `file` itself when absolute, else relative to the folder of
/// the model file that held the element (g.where.file).
std::string geometryFilePath(const GeometrySpec& g);

/// Rewrites every mesh path of `spec`'s bodies as an absolute path (geometryFilePath), so that a
/// flattened copy of the model written elsewhere (a run folder's model.xml) still finds them.
void makeGeometryPathsAbsolute(ModelSpec& spec);

}  // namespace handexo
