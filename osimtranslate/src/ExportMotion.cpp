#include "handexo/osimtranslate/ExportMotion.h"

#include "handexo/base/Diagnostics.h"
#include "handexo/core/Model.h"
#include "handexo/core/SystemBuilder.h"

namespace handexo {

namespace {

constexpr double kDegreesPerRadian = 180.0 / 3.14159265358979323846;

// the model's coordinates the motion holds, in the model's order, with their unit factors
struct MotionColumn {
    std::string name;
    int source = -1;    // its column in the states table
    double scale = 1;  // to the motion's unit: degrees for a rotation
};

std::vector<MotionColumn> chooseColumns(const Model& model, const Table& states,
                                        const std::string& file) {
    std::vector<MotionColumn> columns;
    std::vector<std::string> missing;
    for (const CoordinateInfo& c : model.built().coordinates()) {
        const int source = states.find(c.name);
        if (source < 0) {
            if (!c.isFollower()) missing.push_back(c.name);
            continue;
        }
        // OpenSim converts only rotational coordinates of an inDegrees=yes motion
        columns.push_back(
            {c.name, source, c.motion == MotionType::Rotational ? kDegreesPerRadian : 1.0});
    }
    if (!missing.empty()) {
        std::string list;
        for (const std::string& m : missing) list += (list.empty() ? "'" : ", '") + m + "'";
        throw InputError(SourceLocation{file, 1}, "", "",
                         std::string("the states have no column for the model's coordinate") +
                             (missing.size() > 1 ? "s " : " ") + list +
                             " (a run's states.csv of this model was expected)");
    }
    return columns;
}

}  // namespace

Table calcOsimMotion(const Model& model, const Table& states, const std::string& file) {
    const std::vector<double>& time = requireColumn(states, "time", file);
    const std::vector<MotionColumn> columns = chooseColumns(model, states, file);
    std::vector<std::string> names{"time"};
    for (const MotionColumn& c : columns) names.push_back(c.name);
    Table motion(names);
    motion.inDegrees = true;
    motion.reserve(states.rowCount());
    std::vector<double> row(names.size());
    for (std::size_t r = 0; r < states.rowCount(); ++r) {
        row[0] = time[r];
        for (std::size_t k = 0; k < columns.size(); ++k)
            row[k + 1] = columns[k].scale * states.at(r, columns[k].source);
        motion.appendRow(row);
    }
    return motion;
}

}  // namespace handexo
