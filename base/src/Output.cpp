#include "handexo/base/Output.h"

namespace handexo {

std::string toString(OutputStage stage) {
    switch (stage) {
        case OutputStage::Time:
            return "time";
        case OutputStage::Position:
            return "position";
        case OutputStage::Velocity:
            return "velocity";
        case OutputStage::Dynamics:
            return "dynamics";
        case OutputStage::Acceleration:
            return "acceleration";
    }
    return "?";
}

std::string toString(OutputType type) {
    switch (type) {
        case OutputType::Real:
            return "real";
        case OutputType::Vec3:
            return "vec3";
        case OutputType::Quaternion:
            return "quaternion";
    }
    return "?";
}

int outputWidth(OutputType type) {
    return int(outputSuffixes(type).size());
}

const std::vector<std::string>& outputSuffixes(OutputType type) {
    static const std::vector<std::string> real{""}, vec3{"_x", "_y", "_z"},
        quaternion{"_w", "_x", "_y", "_z"};
    switch (type) {
        case OutputType::Vec3:
            return vec3;
        case OutputType::Quaternion:
            return quaternion;
        default:
            return real;
    }
}

namespace detail {
std::string fillPlaceholder(const std::string& pattern, const std::string& value) {
    const auto open = pattern.find('<'), close = pattern.find('>');
    if (open == std::string::npos || close == std::string::npos || close < open) return pattern;
    return pattern.substr(0, open) + value + pattern.substr(close + 1);
}
}  // namespace detail

OutputInfo& OutputTable::add(OutputInfo info, Binder bind) {
    for (const auto& e : m_entries)
        if (e.info.name == info.name)
            throw std::logic_error("output '" + info.name + "' declared twice");
    m_entries.push_back({std::move(info), std::move(bind)});
    return m_entries.back().info;
}

std::vector<BoundOutput> OutputTable::bind(const Component& c, const Model& model) const {
    std::vector<BoundOutput> all;
    for (const auto& e : m_entries) {
        std::vector<BoundOutput> some = e.bind(c, model, e.info);
        for (auto& b : some) all.push_back(std::move(b));
    }
    return all;
}

}  // namespace handexo
