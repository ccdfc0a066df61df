#pragma once
// An OpenSim GeometryPath as a handexo muscle's path: its points of the three kinds in order, and
// its wraps with their ranges in handexo's form (PathWrapSpec.h).

#include <vector>

#include "ImportContext.h"
#include "handexo/muscles/PathPointSpec.h"
#include "handexo/muscles/PathWrapSpec.h"

namespace handexo::osimport {

/// The points of `muscle`'s path. Throws InputError for a moving point without its functions.
std::vector<PathPointSpec> importPathPoints(const OsimMuscle& muscle);

/// The wraps of `muscle`'s path (a wrap naming no wrap object, or whose range holds fewer than
/// two points, is left out with a note).
std::vector<PathWrapSpec> importPathWraps(ImportContext& context, const OsimMuscle& muscle);

}  // namespace handexo::osimport
