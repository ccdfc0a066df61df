#include "handexo/base/Registry.h"

#include <cctype>
#include <stdexcept>

#include "handexo/base/ModelSpec.h"

namespace handexo {

void Registry::add(ComponentType type) {
    const std::string tag = type.tag;
    if (!type.outputs) type.outputs = std::make_shared<const OutputTable>();
    for (const auto& a : type.attributes->attributes())
        if (a.isInState() && a.width() == 0)
            throw std::logic_error("component type '" + tag + "': attribute '" + a.name() +
                                   "' is not numeric and cannot live in the State");
    if (!m_types.emplace(tag, std::move(type)).second)
        throw std::logic_error("component type '" + tag + "' registered twice");
}

const ComponentType* Registry::find(const std::string& tag) const {
    const auto it = m_types.find(tag);
    return it == m_types.end() ? nullptr : &it->second;
}

const ComponentType& Registry::get(const std::string& tag) const {
    if (const ComponentType* t = find(tag)) return *t;
    throw std::logic_error("component type '" + tag + "' is not registered");
}

std::vector<std::string> Registry::tags() const {
    std::vector<std::string> t;
    for (const auto& [tag, type] : m_types) t.push_back(tag);
    return t;
}

namespace {
std::string lowerCase(std::string s) {
    for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
    return s;
}
}  // namespace

void Registry::addIncludeFormat(IncludeFormat format) {
    const std::string extension = lowerCase(format.extension);
    if (!m_includeFormats.emplace(extension, std::move(format)).second)
        throw std::logic_error("include format '" + extension + "' registered twice");
}

const IncludeFormat* Registry::findIncludeFormat(const std::string& extension) const {
    const auto it = m_includeFormats.find(lowerCase(extension));
    return it == m_includeFormats.end() ? nullptr : &it->second;
}

namespace {
bool sameRecord(const AttributeTable& table, const Record& a, const Record& b) {
    for (const auto& attribute : table.attributes())
        if (attribute.format(a) != attribute.format(b)) return false;
    for (const auto& list : table.childLists()) {
        if (list.size(a) != list.size(b)) return false;
        for (std::size_t i = 0; i < list.size(a); ++i) {
            if (list.holds(a, i) != list.holds(b, i)) return false;
            if (list.holds(a, i) && !sameRecord(*list.table, list.at(a, i), list.at(b, i)))
                return false;
        }
    }
    return true;
}
}  // namespace

bool sameSpec(const Registry& registry, const ComponentSpec& a, const ComponentSpec& b) {
    if (a.typeName() != b.typeName() || a.name != b.name) return false;
    return sameRecord(*registry.get(a.typeName()).attributes, a, b);
}

void setAttribute(const Registry& registry, ComponentSpec& spec, const std::string& attribute,
                  const std::string& value) {
    const AttributeTable& table = *registry.get(spec.typeName()).attributes;
    std::string name = attribute;
    bool degrees = false;
    const Attribute* a = table.find(name);
    if (!a && name.size() > 4 && name.compare(name.size() - 4, 4, "_deg") == 0) {
        name = name.substr(0, name.size() - 4);
        a = table.find(name);
        degrees = a && a->acceptsDegrees();
        if (!degrees) a = nullptr;
    }
    if (!a) {
        std::string message = "has no attribute '" + attribute + "'";
        const std::string guess = closestName(attribute, table.names());
        if (!guess.empty()) message += "; did you mean '" + guess + "'?";
        throw InputError(spec.where, spec.typeName(), spec.name, message);
    }
    std::string why;
    if (!a->parse(spec, value, degrees, why))
        throw InputError(spec.where, spec.typeName(), spec.name, attribute + " " + why);
}

namespace {
const Attribute& requireAttribute(const Registry& registry, const ComponentSpec& spec,
                                  const std::string& attribute) {
    if (const Attribute* a = registry.get(spec.typeName()).attributes->find(attribute)) return *a;
    throw InputError(spec.where, spec.typeName(), spec.name,
                     "has no attribute '" + attribute + "'");
}
}  // namespace

std::string attributeText(const Registry& registry, const ComponentSpec& spec,
                          const std::string& attribute) {
    return requireAttribute(registry, spec, attribute).format(spec);
}

double attributeNumber(const Registry& registry, const ComponentSpec& spec,
                       const std::string& attribute) {
    const std::vector<double> x = requireAttribute(registry, spec, attribute).numbers(spec);
    if (x.empty())
        throw InputError(spec.where, spec.typeName(), spec.name,
                         "attribute '" + attribute + "' is not a number");
    return x.front();
}

double attributeNumberOr(const Registry& registry, const ComponentSpec& spec,
                         const std::string& attribute, double fallback) {
    const Attribute* a = registry.get(spec.typeName()).attributes->find(attribute);
    const std::vector<double> x = a ? a->numbers(spec) : std::vector<double>{};
    return x.empty() ? fallback : x.front();
}

}  // namespace handexo
