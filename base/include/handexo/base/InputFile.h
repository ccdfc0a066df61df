#pragma once
/// \file
/// Reading input files within limits: a file handexo reads (a model, an include, a study, sweep
/// or session file, a table, a recording) must be a regular file no larger than its limit, so
/// that `/dev/zero`, a pipe, a directory or a runaway file is an error naming the place that
/// asked for it, never a read that goes on for ever.
///
/// \par The limits and where to set them
/// Each has a default and an environment variable that overrides it (a whole number; read once,
/// when first needed); C++ code may call setReadLimits() instead.
/// | limit | default | variable |
/// |---|---|---|
/// | bytes of a model, study, sweep or session file, and of each include | 16 MiB |
/// `HANDEXO_MAX_MODEL_BYTES` | | include depth (a file including a file ...) | 16 |
/// `HANDEXO_MAX_INCLUDE_DEPTH` | | bytes of a table or recording (.csv, .sto, .mat), and of the
/// data a .mat declares | 1 GiB | `HANDEXO_MAX_DATA_BYTES` | | rows of a table, elements of a .mat
/// variable | 10,000,000 | `HANDEXO_MAX_ROWS` | | bytes of one line of a table | 1 MiB |
/// `HANDEXO_MAX_LINE_BYTES` | | columns of a table, variables of a .mat | 10,000 |
/// `HANDEXO_MAX_COLUMNS` |

#include <cstdint>
#include <string>

#include "handexo/base/Diagnostics.h"

namespace handexo {

struct ReadLimits {
    std::uint64_t maxModelBytes = std::uint64_t(16) << 20;
    int maxIncludeDepth = 16;
    std::uint64_t maxDataBytes = std::uint64_t(1) << 30;
    std::uint64_t maxRows = 10000000;
    std::uint64_t maxLineBytes = std::uint64_t(1) << 20;
    std::uint64_t maxColumns = 10000;
};

/// The limits in force: the defaults overridden by the environment, or what setReadLimits set.
/// Throws InputError for a variable that is not a whole number.
const ReadLimits& readLimits();
/// Replaces the limits (for programs and tests; not while other threads read files).
void setReadLimits(const ReadLimits& limits);

/// The whole of file `path`, which must be a regular file of at most `maxBytes` bytes (the limit
/// `variable` sets). Otherwise an InputError at `from` (the line that named the file; the file
/// itself when empty) that says what the file is for (`what`, e.g. "included file") and why.
std::string readInputFile(const std::string& path, std::uint64_t maxBytes, const char* variable,
                          const SourceLocation& from, const std::string& what);

/// Throws the same InputError as readInputFile would, without reading (for readers that open
/// the file themselves, as matio does); returns the file's size in bytes.
std::uint64_t checkInputFile(const std::string& path, std::uint64_t maxBytes, const char* variable,
                             const SourceLocation& from, const std::string& what);

}  // namespace handexo
