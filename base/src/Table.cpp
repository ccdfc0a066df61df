#include "handexo/base/Table.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "handexo/base/AtomicFile.h"
#include "handexo/base/Diagnostics.h"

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

namespace {

void writeRows(const Table& t, char separator, std::ostream& out) {
    for (std::size_t c = 0; c < t.columnCount(); ++c)
        out << (c ? std::string(1, separator) : "") << t.columns()[c];
    out << '\n';
    // std::to_chars with precision 15 writes what printf's %.15g does, several times faster
    std::string line;
    char buffer[32];
    for (std::size_t r = 0; r < t.rowCount(); ++r) {
        line.clear();
        for (std::size_t c = 0; c < t.columnCount(); ++c) {
            if (c) line += separator;
            const auto end = std::to_chars(buffer, buffer + sizeof buffer, t.at(r, c),
                                           std::chars_format::general, 15);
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

std::string toCsv(const Table& table) {
    std::ostringstream out;
    writeRows(table, ',', out);
    return out.str();
}

std::string toSto(const Table& table) {
    std::ostringstream out;
    out << table.name << "\nversion=1\nnRows=" << table.rowCount()
        << "\nnColumns=" << table.columnCount()
        << "\ninDegrees=" << (table.inDegrees ? "yes" : "no") << "\nendheader\n";
    writeRows(table, '\t', out);
    return out.str();
}

void writeCsv(const Table& table, const std::string& path) {
    writeFileAtomically(path, toCsv(table));
}
void writeSto(const Table& table, const std::string& path) {
    writeFileAtomically(path, toSto(table));
}

Table readTable(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(SourceLocation{path, 0}, "", "", "cannot open table file");
    std::ostringstream text;
    text << in.rdbuf();
    return parseTable(text.str(), path);
}

Table parseTable(const std::string& text, const std::string& fileName) {
    Diagnostics diagnostics;
    std::istringstream in(text);
    std::string line;
    int lineNumber = 0;
    bool sto = endsWith(fileName, ".sto") || endsWith(fileName, ".mot") ||
               text.find("\nendheader") != std::string::npos;
    std::string name = "handexo";
    bool inDegrees = false;
    long declaredRows = -1;
    if (sto) {
        bool ended = false;
        while (std::getline(in, line)) {
            ++lineNumber;
            if (!line.empty() && line.back() == '\r') line.pop_back();
            if (line == "endheader") {
                ended = true;
                break;
            }
            if (lineNumber == 1 && line.find('=') == std::string::npos) name = line;
            if (line.rfind("inDegrees=", 0) == 0) inDegrees = line.substr(10) == "yes";
            if (line.rfind("nRows=", 0) == 0) declaredRows = std::atol(line.c_str() + 6);
        }
        if (!ended) {
            diagnostics.error({fileName, lineNumber}, "", "",
                              "no 'endheader' line in the .sto header");
            diagnostics.throwIfErrors();
        }
    }
    if (!std::getline(in, line)) {
        diagnostics.error({fileName, lineNumber + 1}, "", "", "expected a line of column names");
        diagnostics.throwIfErrors();
    }
    ++lineNumber;
    Table table(split(line, !sto));
    table.name = name;
    table.inDegrees = inDegrees;
    std::vector<double> row(table.columnCount());
    while (std::getline(in, line) && !diagnostics.full()) {
        ++lineNumber;
        if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
        const auto fields = split(line, !sto);
        if (fields.size() != table.columnCount()) {
            diagnostics.error({fileName, lineNumber}, "", "",
                              "expected " + std::to_string(table.columnCount()) + " values, got " +
                                  std::to_string(fields.size()));
            continue;
        }
        for (std::size_t c = 0; c < fields.size(); ++c) {
            char* end = nullptr;
            row[c] = std::strtod(fields[c].c_str(), &end);
            if (fields[c].empty() || *end != '\0') {
                diagnostics.error(
                    {fileName, lineNumber}, "", "",
                    "column '" + table.columns()[c] + "': '" + fields[c] + "' is not a number");
            }
        }
        table.appendRow(row);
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
