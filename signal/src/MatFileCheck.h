#pragma once
// A MATLAB level-5 .mat file checked before matio reads it: matio allocates what a variable
// declares (its dimensions, cells, fields) and reads short data without saying so, so every
// declared size is checked here against the bytes that are really there and against the read
// limits (InputFile.h). A file that passes holds complete data elements that match their
// declarations; one that does not is an InputError naming the file and the variable.

#include <string>

#include "handexo/base/InputFile.h"

namespace handexo::signal {

/// Checks `bytes`, the whole of .mat file `path`. Accepts level-5 files (MATLAB -v6 and -v7,
/// compressed or not, either byte order) whose variables are numeric, char, logical, sparse,
/// cell or struct arrays; rejects v4 and v7.3 (HDF5) files and MATLAB objects. Throws InputError
/// at `path` naming the variable and what does not add up.
void checkMatFile(const std::string& bytes, const std::string& path, const ReadLimits& limits);

}  // namespace handexo::signal
