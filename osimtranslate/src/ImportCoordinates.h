#pragma once
// An OpenSim coordinate as a handexo joint's coordinate: its name, range, default value and
// speed, locked, clamped. What handexo asks beyond OpenSim (a default within the range, a locked
// coordinate at rest) is made so, with a note; a prescribed coordinate's motion is left out.

#include "ImportContext.h"
#include "handexo/core/Joint.h"
#include "handexo/core/JointCoordinate.h"

namespace handexo::osimport {

/// `c` as handexo holds it (JointCoordinate's fields), after the adjustments above.
CoordinateSpec importCoordinate(ImportContext& context, const OsimJoint& joint,
                                const OsimCoordinate& c);

/// Fills the one coordinate of a pin or slider spec from `c`.
void setCoordinateFields(CoordinateFields& out, const CoordinateSpec& c);

}  // namespace handexo::osimport
