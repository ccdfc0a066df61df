#pragma once
/// \file
/// The plain, copyable description of one component as an XML element gives it.

#include <memory>
#include <string>

#include "handexo/base/Attribute.h"

namespace handexo {

/// Base of every component spec. Specs are plain data with documented units and defaults (the
/// default-constructed value is the default); a ModelSpec is a list of them. Parametric studies
/// copy and edit specs; components are built from them and never see XML.
struct ComponentSpec : Record {
    std::string name;  ///< unique within a model

    virtual std::string typeName() const = 0;
    virtual std::unique_ptr<ComponentSpec> clone() const = 0;
};

/// CRTP helper: `struct BodySpec : SpecOf<BodySpec> { static constexpr auto kTypeName = "Body"; }`.
template <class Derived>
struct SpecOf : ComponentSpec {
    std::string typeName() const override { return Derived::kTypeName; }
    std::unique_ptr<ComponentSpec> clone() const override {
        return std::make_unique<Derived>(static_cast<const Derived&>(*this));
    }
};

}  // namespace handexo
