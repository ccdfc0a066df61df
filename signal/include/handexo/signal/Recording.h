#pragma once
/// \file
/// A recorded file as named numeric columns, read from CSV, OpenSim .sto or MATLAB .mat (one
/// numeric vector variable per column, or a 1x1 struct whose fields are the columns), remembering
/// where each row came from so that messages name the file and line (or element).

#include <string>
#include <vector>

#include "handexo/base/Diagnostics.h"
#include "handexo/base/Table.h"

namespace handexo::signal {

struct Recording {
    std::string file;
    Table table;
    bool mat = false;           ///< read from a .mat file (rows are elements, not lines)
    int headerLine = 1;         ///< line of the column names (text files)
    std::vector<int> rowLines;  ///< line of each row (text files)

    /// The location of row `row` (its line in a text file; the file alone for .mat).
    SourceLocation where(std::size_t row) const;
    /// "line 12" or "element 12" (1-based) for messages.
    std::string rowName(std::size_t row) const;
    /// The column `name`, or an InputError at the header naming `role`, the columns there are and
    /// the closest one.
    const std::vector<double>& require(const std::string& name, const std::string& role) const;
};

/// Reads `path` by its extension (.mat; otherwise as readTable does). Throws InputError.
Recording readRecording(const std::string& path);

/// Writes the table as a MATLAB level 5 .mat file (zlib-compressed): one double column vector per
/// column (a name that is no MATLAB identifier gets its other characters replaced by '_').
void writeMat(const Table& table, const std::string& path);

}  // namespace handexo::signal
