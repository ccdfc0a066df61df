#pragma once
/// \file
/// The data a viewer page draws, as versioned JSON (the page computes nothing physical).
///
/// \par Format (`"format": "handexo-view"`, `"version": 1`)
/// \code{.json}
/// { "format": "handexo-view", "version": 1, "generator": "handexo 0.1.0",
///   "model": {
///     "bodies": ["hand", ...],
///     "shapes": [{"body": 0, "shape": "capsule", "origin": "Body 'hand'", "position": [x,y,z],
///                 "quaternion": [x,y,z,w], "radius": r, "length": l, "tubeRadius": t,
///                 "size": [..], "radii": [..], "color": [r,g,b], "opacity": 1,
///                 "mesh": {"positions": [x,y,z,...], "indices": [i,j,k,...]}}, ...],
///     "muscles": [{"name": "FDS", "points": 7, "group": "flexor", "maxIsometricForce": 61.2}],
///     "rings": [{"name": "index_ring", "ringBody": "index_part", "fingerBody": "..."}] },
///   "quantities": {"activation": {"label": "activation", "unit": "", "min": 0, "max": 1}, ...},
///   "forceScale": 0.02,
///   "runs": [{"label": "passive", "source": "DIR", "frames": 1501, "time": [...],
///             "bodyPoses": [...], "musclePoints": [...], "ringCentres": [...],
///             "ringForces": [...], "activation": [[...], ...], "force": [[...]],
///             "normalizedForce": [[...]], "drivenCoordinate": "mcp_flexion",
///             "drivenAngleDeg": [...], "motorAngleDeg": [...], "ringForceZ": [...]}] }
/// \endcode
/// Units: m, N, s, degrees where the key says so. Shapes are in their body's frame (SceneShapes.h);
/// mesh positions are in metres (the geometry's scale applied). `bodyPoses` holds, frame-major,
/// each body's position in ground and its rotation as a unit quaternion (x, y, z, w);
/// `musclePoints` each muscle's path points in ground, muscle by muscle; `ringCentres` and
/// `ringForces` each ring's centre (m) and the force of the finger on the ring (N), in ground.
/// Positions and quaternion components are rounded to 1e-10 (m, or unitless): a pose error
/// below 1e-10 m for points within 0.3 m of a body's origin. `forceScale` is the length of a
/// ring force arrow per newton (m/N), one for every run of the page. A quantity's `min` and
/// `max` are the colour bar's ends, the same for every run.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "handexo/viewer/RunReplay.h"
#include "handexo/viewer/SceneShapes.h"

namespace handexo {

/// The data format version this build writes.
constexpr int kViewerDataVersion = 1;

/// The page's data for `runs` of one model (`info` and `shapes` describe it). Reads the mesh
/// files of mesh shapes (InputError for a bad one).
nlohmann::json makeViewerData(const ViewerModelInfo& info, const std::vector<SceneShape>& shapes,
                              const std::vector<ViewerRun>& runs);

/// Reads each of `paths` (run folders or model files) and replays it: the data of one page, run
/// K labelled labels[K] (or its folder's name). Every path must hold the same bodies and
/// muscles as the first (InputError naming the first that differs).
nlohmann::json makeViewerData(const std::vector<std::string>& paths,
                              const std::vector<std::string>& labels, const Registry& registry);

}  // namespace handexo
