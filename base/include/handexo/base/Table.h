#pragma once
/// \file
/// A table of named numeric columns (a time series), with writers and readers for CSV and
/// OpenSim's `.sto` (version 1 header: name, version, nRows, nColumns, inDegrees, endheader).
/// Both formats hold the same columns. Writes are atomic.

#include <string>
#include <vector>

namespace handexo {

class Table {
public:
    Table() = default;
    explicit Table(std::vector<std::string> columns);

    const std::vector<std::string>& columns() const { return m_names; }
    std::size_t columnCount() const { return m_names.size(); }
    std::size_t rowCount() const { return m_data.empty() ? 0 : m_data.front().size(); }

    /// Appends one row; throws std::invalid_argument when its size is not columnCount().
    void appendRow(const std::vector<double>& row);
    void reserve(std::size_t rows);
    double at(std::size_t row, std::size_t column) const { return m_data[column][row]; }
    /// Index of the column called `name`, or -1.
    int find(const std::string& name) const;
    /// The column called `name`; throws std::out_of_range naming the missing column.
    const std::vector<double>& column(const std::string& name) const;
    const std::vector<double>& column(std::size_t index) const { return m_data[index]; }

    /// Name written in the .sto header (default "handexo").
    std::string name = "handexo";
    /// Whether angles are in degrees (written as inDegrees; handexo writes radians).
    bool inDegrees = false;

private:
    std::vector<std::string> m_names;
    std::vector<std::vector<double>> m_data;  // column-major
};

/// `x` as the tables write it: the shortest text that reads back to the same double (at most 17
/// significant digits; "nan", "inf" and "-inf" for the non-finite).
std::string formatNumber(double x);

/// The column called `name` of `table`, read from `file`; an InputError at the file's first line
/// naming the missing column and the table's columns when there is none.
const std::vector<double>& requireColumn(const Table& table, const std::string& name,
                                         const std::string& file);

/// The table as CSV: a line of column names, then a line per row, each number as formatNumber
/// writes it, so that reading the text back gives the same doubles bit for bit.
std::string toCsv(const Table& table);
std::string toSto(const Table& table);
/// toSto(table) from `csv`, the table's toCsv text: the same lines with tabs, so that a run that
/// writes both files formats each number once (formatting is most of the writing).
std::string toSto(const Table& table, const std::string& csv);
void writeCsv(const Table& table, const std::string& path);
void writeSto(const Table& table, const std::string& path);

/// Reads a CSV or .sto file (chosen by the `.sto`/`.mot` extension or an `endheader` line).
/// Throws InputError with FILE:LINE for an unreadable file, a ragged row or a non-number. The
/// file must be a regular file within the read limits (InputFile.h: bytes, rows, line length,
/// columns); a NUL byte or a UTF-16/32 byte-order mark is an error, a UTF-8 byte-order mark is
/// skipped. Numbers: decimal or exponent notation, and nan/inf as written; a number that
/// overflows (1e999) is an error.
Table readTable(const std::string& path);
/// Where parseTable found a table's lines (1-based): its column names and each row it kept.
struct TableLines {
    int header = 0;
    std::vector<int> rows;
};

/// Reads table text; `fileName` is used in messages and to choose the format. `lines`, when
/// given, receives the line of the column names and of each row.
Table parseTable(const std::string& text, const std::string& fileName, TableLines* lines = nullptr);

}  // namespace handexo
