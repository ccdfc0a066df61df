#pragma once
/// \file
/// One point of a muscle path, as one of three elements gives it (OpenSim's three path point
/// classes). A path lists them in file order, origin first, insertion last:
///  - `<PathPoint body="..." location="x y z"/>`: fixed on a body;
///  - `<ConditionalPathPoint body="..." location="x y z" coordinate="q" range="lo hi"/>`: fixed on
///    a body, and part of the path only while q lies in [lo - 1e-5, hi + 1e-5] (OpenSim's via
///    point and its tolerance);
///  - `<MovingPathPoint body="..." x_coordinate="q1" y_coordinate="q2" z_coordinate="q3">` with
///    three `<Function>` children, x, y and z in that order (FunctionSpec.h): its location in the
///    body frame is (x(q1), y(q2), z(q3)) m, each coordinate clamped to its range first (as
///    OpenSim does). A missing coordinate leaves its function evaluated at 0 (a constant).
///
/// \par Units
/// Locations in m in the body frame B; a conditional range in the coordinate's unit (rad for a
/// rotation, m for a translation); a moving point's functions map the coordinate's unit to m.

#include <string>
#include <vector>

#include "handexo/base/ComponentSpec.h"
#include "handexo/core/FunctionSpec.h"

namespace handexo {

/// Which of the three elements a path point came from.
enum class PathPointKind { Fixed, Conditional, Moving };

/// The element name of a kind ("PathPoint", "ConditionalPathPoint", "MovingPathPoint").
const char* pathPointTag(PathPointKind kind);

/// One point of a muscle path.
struct PathPointSpec : Record {
    PathPointKind kind = PathPointKind::Fixed;
    std::string body;           ///< body the point is on (or "ground")
    Vec3 location{0, 0, 0};     ///< Fixed, Conditional: p_Bo_P, m, in B
    std::string coordinate;     ///< Conditional: the coordinate that switches the point in and out
    std::vector<double> range;  ///< Conditional: lo hi, the coordinate's unit (rad or m)
    /// Moving: the arguments of the x, y and z functions ("" for none: the function at 0)
    std::string x_coordinate, y_coordinate, z_coordinate;
    std::vector<FunctionSpec> functions;  ///< Moving: x, y, z in B, m, of their coordinates
};

}  // namespace handexo
