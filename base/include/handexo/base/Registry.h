#pragma once
/// \file
/// Maps XML element names to component types: their attribute table, a spec factory and a
/// component factory. Filled by explicit calls (registerCoreTypes, registerMuscleTypes, ...) and
/// by plugins.

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "handexo/base/Attribute.h"
#include "handexo/base/Component.h"
#include "handexo/base/ComponentSpec.h"
#include "handexo/base/Output.h"

namespace handexo {

struct ComponentType {
    std::string tag;  ///< XML element name, equal to the spec's kTypeName
    std::string doc;  ///< one line: what the component models
    std::shared_ptr<const AttributeTable> attributes;
    std::shared_ptr<const OutputTable> outputs;  ///< never null (empty for a type without any)
    std::function<std::unique_ptr<ComponentSpec>()> makeSpec;
    std::function<std::unique_ptr<Component>(const ComponentSpec&)> build;
};

class ModelSpec;

/// A model file format other than handexo's that `<include file="...">` reads by its extension
/// (".osim": handexo/osimtranslate/OsimInclude.h). `read` returns the file's components (their
/// `where` in that file) and its warnings (ModelSpec::warnings); it throws InputError.
struct IncludeFormat {
    std::string extension;  ///< with the dot, lower case: ".osim"
    std::string doc;        ///< one line: what the file is
    std::function<ModelSpec(const std::string& path)> read;
};

class Registry {
public:
    /// Registers component type C built from spec S (S::kTypeName is the XML tag), with its
    /// attributes and outputs (none when null).
    template <class S, class C>
    void add(std::string doc, std::shared_ptr<const AttributeTable> table,
             std::shared_ptr<const OutputTable> outputs = nullptr) {
        ComponentType t;
        t.tag = S::kTypeName;
        t.doc = std::move(doc);
        t.attributes = std::move(table);
        t.outputs = outputs ? std::move(outputs) : std::make_shared<const OutputTable>();
        t.makeSpec = [] { return std::make_unique<S>(); };
        t.build = [](const ComponentSpec& s) {
            return std::unique_ptr<Component>(new C(static_cast<const S&>(s)));
        };
        add(std::move(t));
    }
    void add(ComponentType type);

    const ComponentType* find(const std::string& tag) const;
    /// Like find, but throws std::logic_error for a type nobody registered.
    const ComponentType& get(const std::string& tag) const;
    std::vector<std::string> tags() const;

    /// Registers an include format; std::logic_error for an extension registered twice.
    void addIncludeFormat(IncludeFormat format);
    /// The format of files ending in `extension` (".osim", any case), or nullptr.
    const IncludeFormat* findIncludeFormat(const std::string& extension) const;

private:
    std::map<std::string, ComponentType> m_types;
    std::map<std::string, IncludeFormat> m_includeFormats;
};

/// Attribute-wise equality of two specs of one registered type (names, values, child lists).
bool sameSpec(const Registry& registry, const ComponentSpec& a, const ComponentSpec& b);

/// Sets attribute `attribute` of `spec` from text (as the XML would give it; NAME_deg accepted).
/// Throws InputError naming the component and attribute when the value is not acceptable.
void setAttribute(const Registry& registry, ComponentSpec& spec, const std::string& attribute,
                  const std::string& value);

/// The value of attribute `attribute` of `spec` as text (as the XML would give it); InputError at
/// the component's line naming it when its type has no such attribute.
std::string attributeText(const Registry& registry, const ComponentSpec& spec,
                          const std::string& attribute);

/// The (first) number of attribute `attribute` of `spec`; InputError at the component's line
/// naming it when its type has no such numeric attribute.
double attributeNumber(const Registry& registry, const ComponentSpec& spec,
                       const std::string& attribute);

/// The same, or `fallback` when the type has no such numeric attribute (a plugin's type, say).
double attributeNumberOr(const Registry& registry, const ComponentSpec& spec,
                         const std::string& attribute, double fallback);

}  // namespace handexo
