#pragma once
/// \file
/// One wrap of a muscle path: `<PathWrap wrap="NAME" method="hybrid" range="FIRST LAST"/>`, a
/// child of the muscle after its points (OpenSim's PathWrap). A path applies its wraps in file
/// order (WrappedPath.h).
///
/// \par Range
/// FIRST and LAST are positions in the muscle's list of points, 1-based and both included, every
/// <PathPoint>, <ConditionalPathPoint> and <MovingPathPoint> counted in file order whether it is
/// in the path at the moment or not, with 1 <= FIRST < LAST <= the number of points: OpenSim's
/// numbers (its "-1", the first or last point, is written 1 or N here). Left out: the whole path.
/// At a state the range shrinks to the points in the path: the first one at or after FIRST to
/// the last one at or before LAST (findActiveRange, the one place that converts it); with fewer
/// than two such points the wrap does nothing at that state (src/PathWrapRange.h).

#include <string>
#include <vector>

#include "handexo/base/Attribute.h"

namespace handexo {

struct PathWrapSpec : Record {
    std::string wrap;               ///< the wrap object (WrapSphere, WrapCylinder, ...) by name
    std::string method = "hybrid";  ///< ellipsoids: hybrid, midpoint or axial (OpenSim's spellings)
    std::vector<double> range;      ///< FIRST LAST, 1-based positions of points; empty: all
};

}  // namespace handexo
