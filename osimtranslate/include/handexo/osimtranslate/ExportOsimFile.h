#pragma once
/// \file
/// `handexo export MODEL.xml --out MODEL.osim [--strict] [--motion RUN/states.csv]`: reads and
/// builds the handexo model, translates it (ExportOsim.h) and writes the OpenSim 4 file (version
/// 40600) atomically. With `strict`, any element left out is an error and nothing is written.
/// With `motion`, a run's states also go out as MODEL.mot beside it (ExportMotion.h).

#include <iosfwd>
#include <string>

namespace handexo {

class Registry;

struct ExportOsimFileOptions {
    std::string input;   ///< the handexo model file
    std::string output;  ///< the .osim to write
    bool strict = false;
    std::string motion;  ///< a run's states.csv to write as an OpenSim motion, or ""
};

/// Where the motion of `options` goes: the output's path with the extension .mot.
std::string motionFileOf(const ExportOsimFileOptions& options);

/// Writes the file; the notes go to `warnings` one a line. InputError for a model that does not
/// read or build (with `strict`: for every element left out); IoError when it cannot be written.
void exportOsimToFile(const ExportOsimFileOptions& options, const Registry& registry,
                      std::ostream& warnings);

}  // namespace handexo
