#pragma once
/// \file
/// `handexo import MODEL.osim --out MODEL.xml [--strict]`: reads the `.osim`, translates it
/// (ImportOsim.h), checks that the result reads and builds as a handexo model, and writes it
/// atomically. With `strict`, any element left out is an error and nothing is written.

#include <iosfwd>
#include <string>

namespace handexo {

class Registry;

struct ImportOsimFileOptions {
    std::string input;   ///< the .osim file
    std::string output;  ///< the handexo model file to write
    bool strict = false;
    /// apply `<defaults>` written under a renamed type (ReadOsim.h; OpenSim 4 skips them)
    bool applyRenamedDefaults = false;
};

/// Writes the model; the notes go to `warnings` one a line, then a line saying what was written
/// and how many notes of each kind there were. Throws InputError for a file that
/// cannot be read or translated (with `strict`: for every element left out, all at once) and
/// for a translation that does not build; IoError when the output cannot be written.
void importOsimToFile(const ImportOsimFileOptions& options, const Registry& registry,
                      std::ostream& warnings);

}  // namespace handexo
