#pragma once
/// \file
/// What a model file says: an ordered list of component specs (deep-copyable).

#include <memory>
#include <string>
#include <vector>

#include "handexo/base/ComponentSpec.h"

namespace handexo {

class ModelSpec {
public:
    ModelSpec() = default;
    ModelSpec(const ModelSpec& other);
    ModelSpec& operator=(const ModelSpec& other);
    ModelSpec(ModelSpec&&) noexcept = default;
    ModelSpec& operator=(ModelSpec&&) noexcept = default;

    /// The file the spec was read from ("" when built in code); relative paths resolve against it.
    std::string sourceFile;
    /// What reading found worth saying that is no error, one `FILE:LINE: warning: ...` each
    /// (an included `.osim`'s elements left out, say: Registry's IncludeFormat).
    std::vector<std::string> warnings;

    void add(std::unique_ptr<ComponentSpec> spec) { m_specs.push_back(std::move(spec)); }
    template <class S>
    S& add(S spec) {
        auto owned = std::make_unique<S>(std::move(spec));
        S& ref = *owned;
        m_specs.push_back(std::move(owned));
        return ref;
    }

    std::size_t size() const { return m_specs.size(); }
    const ComponentSpec& at(std::size_t i) const { return *m_specs[i]; }
    ComponentSpec& upd(std::size_t i) { return *m_specs[i]; }

    /// The spec named `name`, or nullptr.
    const ComponentSpec* find(const std::string& name) const;
    ComponentSpec* upd(const std::string& name);
    template <class S>
    const S* findAs(const std::string& name) const {
        return dynamic_cast<const S*>(find(name));
    }
    std::vector<std::string> names() const;

private:
    std::vector<std::unique_ptr<ComponentSpec>> m_specs;
};

}  // namespace handexo
