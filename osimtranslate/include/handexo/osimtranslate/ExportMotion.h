#pragma once
/// \file
/// A run's motion as an OpenSim motion file (`.mot`), so that the exported model (ExportOsim.h)
/// plays the run in OpenSim's GUI: `handexo export MODEL.xml --out MODEL.osim --motion
/// RUN/states.csv` writes MODEL.mot beside MODEL.osim.
///
/// \par The file
/// OpenSim's Storage format: the motion's name, `version=1`, `nRows=`, `nColumns=`,
/// `inDegrees=yes`, `endheader`, then a line of tab-separated column labels and a line per row.
/// Columns: `time` (s) and every coordinate of the model that the run recorded, in the model's
/// coordinate order, named as the coordinate; a rotational coordinate in degrees, a translational
/// one in m (OpenSim converts the rotational columns of an `inDegrees=yes` file back to rad).
/// Speeds are not written: OpenSim's GUI plays coordinates. A coordinate the exported model lacks
/// (the exoskeleton's gear, left out of the .osim) is a column OpenSim ignores with a warning.

#include <string>

#include "handexo/base/Table.h"

namespace handexo {

class Model;

/// The motion of `states` (its table has inDegrees set: toSto writes it as the .mot above), a run's states.csv (`time`, then each coordinate's value in rad or m,
/// then the speeds; StateRecorder), read from `file`, for `model`: time and each coordinate of
/// the model that the table holds, rotational ones in degrees. InputError at `file` when it has
/// no `time` column, or lacks a coordinate of the model that has a mobility of its own (the
/// states are not of this model); a geared follower's coordinate (no state of its own) is
/// written when the table has it and skipped when not.
Table calcOsimMotion(const Model& model, const Table& states, const std::string& file);

}  // namespace handexo
