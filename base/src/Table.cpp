#include "handexo/base/Table.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

#include "handexo/base/AtomicFile.h"
#include "handexo/base/Diagnostics.h"
#include "handexo/base/InputFile.h"

namespace handexo {

Table::Table(std::vector<std::string> columns)
    : m_names(std::move(columns)), m_data(m_names.size()) {}

void Table::appendRow(const std::vector<double>& row) {
    if (row.size() != m_names.size())
        throw std::invalid_argument("row of " + std::to_string(row.size()) + " values for " +
                                    std::to_string(m_names.size()) + " columns");
    for (std::size_t c = 0; c < row.size(); ++c) m_data[c].push_back(row[c]);
}

void Table::reserve(std::size_t rows) {
    for (auto& c : m_data) c.reserve(rows);
}

int Table::find(const std::string& name) const {
    for (std::size_t i = 0; i < m_names.size(); ++i)
        if (m_names[i] == name) return static_cast<int>(i);
    return -1;
}

const std::vector<double>& Table::column(const std::string& name) const {
    const int i = find(name);
    if (i < 0) throw std::out_of_range("no column '" + name + "'");
    return m_data[i];
}

const std::vector<double>& requireColumn(const Table& table, const std::string& name,
                                         const std::string& file) {
    if (table.find(name) >= 0) return table.column(name);
    // the columns it has, the first few
    std::string has;
    const std::size_t shown = std::min<std::size_t>(table.columnCount(), 8);
    for (std::size_t c = 0; c < shown; ++c) has += (c ? ", " : "") + table.columns()[c];
    if (shown < table.columnCount()) has += ", ...";
    throw InputError(SourceLocation{file, 1}, "", "",
                     "no column '" + name + "' (the table has " +
                         (has.empty() ? std::string("none") : has) + ")");
}

namespace {

void writeRows(const Table& t, char separator, std::ostream& out) {
    for (std::size_t c = 0; c < t.columnCount(); ++c)
        out << (c ? std::string(1, separator) : "") << t.columns()[c];
    out << '\n';
    // std::to_chars without a precision writes the shortest text that reads back to the same
    // double (at most 17 digits), several times faster than printf
    std::string line;
    char buffer[32];
    for (std::size_t r = 0; r < t.rowCount(); ++r) {
        line.clear();
        for (std::size_t c = 0; c < t.columnCount(); ++c) {
            if (c) line += separator;
            const auto end = std::to_chars(buffer, buffer + sizeof buffer, t.at(r, c));
            line.append(buffer, end.ptr);
        }
        line += '\n';
        out.write(line.data(), std::streamsize(line.size()));
    }
}

bool endsWith(const std::string& s, const std::string& suffix) {
    return s.size() >= suffix.size() &&
           s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::vector<std::string> split(const std::string& line, bool csv) {
    std::vector<std::string> fields;
    if (csv) {
        std::string field;
        std::istringstream in(line);
        while (std::getline(in, field, ',')) fields.push_back(field);
        if (!line.empty() && line.back() == ',') fields.emplace_back();
    } else {
        std::istringstream in(line);
        std::string field;
        while (in >> field) fields.push_back(field);
    }
    for (auto& f : fields) {
        const auto b = f.find_first_not_of(" \t\r");
        const auto e = f.find_last_not_of(" \t\r");
        f = b == std::string::npos ? "" : f.substr(b, e - b + 1);
    }
    return fields;
}

}  // namespace

std::string formatNumber(double x) {
    char buffer[32];
    const auto end = std::to_chars(buffer, buffer + sizeof buffer, x);
    return std::string(buffer, end.ptr);
}

std::string toCsv(const Table& table) {
    std::ostringstream out;
    writeRows(table, ',', out);
    return out.str();
}

namespace {
std::string stoHeader(const Table& table) {
    std::ostringstream out;
    out << table.name << "\nversion=1\nnRows=" << table.rowCount()
        << "\nnColumns=" << table.columnCount()
        << "\ninDegrees=" << (table.inDegrees ? "yes" : "no") << "\nendheader\n";
    return out.str();
}
bool anyNameHasComma(const Table& table) {
    for (const std::string& name : table.columns())
        if (name.find(',') != std::string::npos) return true;
    return false;
}
}  // namespace

std::string toSto(const Table& table) {
    std::ostringstream out;
    out << stoHeader(table);
    writeRows(table, '\t', out);
    return out.str();
}

std::string toSto(const Table& table, const std::string& csv) {
    // numbers hold no commas; a column name could (then its CSV line is ambiguous)
    if (anyNameHasComma(table)) return toSto(table);
    std::string sto = stoHeader(table);
    const std::size_t body = sto.size();
    sto += csv;
    std::replace(sto.begin() + std::ptrdiff_t(body), sto.end(), ',', '\t');
    return sto;
}

void writeCsv(const Table& table, const std::string& path) {
    writeFileAtomically(path, toCsv(table));
}
void writeSto(const Table& table, const std::string& path) {
    writeFileAtomically(path, toSto(table));
}

Table readTable(const std::string& path) {
    return parseTable(
        readInputFile(path, readLimits().maxDataBytes, "HANDEXO_MAX_DATA_BYTES", {}, "table file"),
        path);
}

namespace {

// what no text table holds: a NUL byte (a binary or corrupt file) and a UTF-16/32 byte-order
// mark. A UTF-8 byte-order mark (spreadsheets write one) is accepted and skipped on purpose.
std::size_t checkEncoding(const std::string& text, const std::string& fileName) {
    const auto starts = [&](const char* bom, std::size_t n) {
        return text.size() >= n && text.compare(0, n, bom, n) == 0;
    };
    if (starts("\x00\x00\xFE\xFF", 4) || starts("\xFF\xFE", 2) || starts("\xFE\xFF", 2))
        throw InputError(SourceLocation{fileName, 1}, "", "",
                         "the file is UTF-16 or UTF-32 text (its byte-order mark says so); "
                         "expected UTF-8 or ASCII");
    const std::size_t nul = text.find('\0');
    if (nul != std::string::npos) {
        const int line = 1 + int(std::count(text.begin(), text.begin() + nul, '\n'));
        throw InputError(SourceLocation{fileName, line}, "", "",
                         "a NUL byte (at byte " + std::to_string(nul) +
                             "): a binary or corrupt file, not a text table");
    }
    return starts("\xEF\xBB\xBF", 3) ? 3 : 0;
}

// a field as a number: the whole field, or nan/inf as the writers write them; "" when it is
// one, else what is wrong with it
std::string toNumber(const std::string& field, double& x) {
    const char* first = field.data();
    const char* last = first + field.size();
    if (first != last && *first == '+') ++first;  // from_chars takes no '+'
    const auto r = std::from_chars(first, last, x);
    if (r.ec == std::errc::result_out_of_range && r.ptr == last)
        return "is out of range (beyond a finite double)";
    return r.ec == std::errc() && r.ptr == last && first != last ? "" : "is not a number";
}

}  // namespace

Table parseTable(const std::string& text, const std::string& fileName, TableLines* lines) {
    const ReadLimits& limits = readLimits();
    Diagnostics diagnostics;
    const std::size_t begin = checkEncoding(text, fileName);
    std::istringstream in(begin ? text.substr(begin) : text);
    std::string line;
    int lineNumber = 0;
    bool sto = endsWith(fileName, ".sto") || endsWith(fileName, ".mot") ||
               text.find("\nendheader") != std::string::npos;
    std::string name = "handexo";
    bool inDegrees = false;
    long declaredRows = -1;
    // every line through here: the line limit, and no line is read past the row limit
    auto nextLine = [&]() -> bool {
        if (!std::getline(in, line)) return false;
        ++lineNumber;
        if (line.size() > limits.maxLineBytes)
            throw InputError(SourceLocation{fileName, lineNumber}, "", "",
                             "a line of " + std::to_string(line.size()) +
                                 " bytes, more than the limit of " +
                                 std::to_string(limits.maxLineBytes) + " (HANDEXO_MAX_LINE_BYTES)");
        return true;
    };
    if (sto) {
        bool ended = false;
        while (nextLine()) {
            if (!line.empty() && line.back() == '\r') line.pop_back();
            if (line == "endheader") {
                ended = true;
                break;
            }
            if (lineNumber == 1 && line.find('=') == std::string::npos) name = line;
            if (line.rfind("inDegrees=", 0) == 0) inDegrees = line.substr(10) == "yes";
            if (line.rfind("nRows=", 0) == 0) {
                char* end = nullptr;
                declaredRows = std::strtol(line.c_str() + 6, &end, 10);
                if (*end != '\0' || declaredRows < 0) declaredRows = -1;
            }
        }
        if (!ended) {
            diagnostics.error({fileName, lineNumber}, "", "",
                              "no 'endheader' line in the .sto header");
            diagnostics.throwIfErrors();
        }
    }
    if (!nextLine()) {
        diagnostics.error({fileName, lineNumber + 1}, "", "", "expected a line of column names");
        diagnostics.throwIfErrors();
    }
    Table table(split(line, !sto));
    if (lines) lines->header = lineNumber;
    // (a table of no columns would hold no rows, whatever lines follow)
    if (table.columnCount() == 0) {
        diagnostics.error({fileName, lineNumber}, "", "",
                          "expected a line of column names, got a blank line");
        diagnostics.throwIfErrors();
    }
    if (table.columnCount() > limits.maxColumns)
        throw InputError(SourceLocation{fileName, lineNumber}, "", "",
                         std::to_string(table.columnCount()) + " columns, more than the limit of " +
                             std::to_string(limits.maxColumns) + " (HANDEXO_MAX_COLUMNS)");
    table.name = name;
    table.inDegrees = inDegrees;
    std::vector<double> row(table.columnCount());
    while (!diagnostics.full() && nextLine()) {
        if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
        if (table.rowCount() >= limits.maxRows)
            throw InputError(
                SourceLocation{fileName, lineNumber}, "", "",
                "more than " + std::to_string(limits.maxRows) + " rows (HANDEXO_MAX_ROWS)");
        const auto fields = split(line, !sto);
        if (fields.size() != table.columnCount()) {
            diagnostics.error({fileName, lineNumber}, "", "",
                              "expected " + std::to_string(table.columnCount()) + " values, got " +
                                  std::to_string(fields.size()));
            continue;
        }
        bool good = true;
        for (std::size_t c = 0; c < fields.size(); ++c) {
            const std::string why = toNumber(fields[c], row[c]);
            if (!why.empty()) {
                good = false;
                diagnostics.error(
                    {fileName, lineNumber}, "", "",
                    "column '" + table.columns()[c] + "': '" + fields[c] + "' " + why);
            }
        }
        if (good) {
            table.appendRow(row);
            if (lines) lines->rows.push_back(lineNumber);
        }
    }
    if (declaredRows >= 0 && !diagnostics.hasErrors() &&
        static_cast<std::size_t>(declaredRows) != table.rowCount()) {
        diagnostics.error({fileName, 0}, "", "",
                          "header says nRows=" + std::to_string(declaredRows) + " but " +
                              std::to_string(table.rowCount()) + " rows follow");
    }
    diagnostics.throwIfErrors();
    return table;
}

}  // namespace handexo
