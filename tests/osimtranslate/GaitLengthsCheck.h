#pragma once
// Reading OpenSim's motion (.mot) and results (.sto) tables for the gait checks of
// ImportOsimTest: whitespace-separated columns after `endheader`, the first row the labels.

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace handexo::test {

struct OsimTable {
    std::vector<std::string> labels;
    std::vector<std::vector<double>> rows;
};

inline OsimTable readOsimTable(const std::string& file) {
    std::ifstream in(file);
    OsimTable t;
    std::string line;
    while (std::getline(in, line) && line.rfind("endheader", 0) != 0) {
    }
    std::getline(in, line);
    std::stringstream labels(line);
    for (std::string l; labels >> l;) t.labels.push_back(l);
    while (std::getline(in, line)) {
        std::stringstream values(line);
        std::vector<double> row;
        for (double v; values >> v;) row.push_back(v);
        if (row.size() == t.labels.size()) t.rows.push_back(row);
    }
    return t;
}

/// The coordinate a motion column names: `/jointset/J/C/value` or plain `C`.
inline std::string coordinateOfColumn(const std::string& label) {
    if (label.empty() || label[0] != '/') return label;
    const auto end = label.rfind('/');
    const auto start = label.rfind('/', end - 1);
    return label.substr(start + 1, end - start - 1);
}

/// The muscle a results column names: `/forceset/M|length`.
inline std::string muscleOfColumn(const std::string& label) {
    const auto bar = label.find('|');
    return label.substr(std::string("/forceset/").size(), bar - std::string("/forceset/").size());
}

}  // namespace handexo::test
