#pragma once
/// \file
/// `handexo export MODEL.xml --out MODEL.osim [--strict]`: reads and builds the handexo model,
/// translates it (ExportOsim.h) and writes the OpenSim 4 file (version 40600) atomically. With
/// `strict`, any element left out is an error and nothing is written.

#include <iosfwd>
#include <string>

namespace handexo {

class Registry;

struct ExportOsimFileOptions {
    std::string input;   ///< the handexo model file
    std::string output;  ///< the .osim to write
    bool strict = false;
};

/// Writes the file; the notes go to `warnings` one a line. InputError for a model that does not
/// read or build (with `strict`: for every element left out); IoError when it cannot be written.
void exportOsimToFile(const ExportOsimFileOptions& options, const Registry& registry,
                      std::ostream& warnings);

}  // namespace handexo
