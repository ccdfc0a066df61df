#pragma once
/// \file
/// Fixes the child to the parent: B's orientation is F's and `location_in_child` lies on F's
/// origin. Adds no degree of freedom.

#include "handexo/core/Joint.h"

namespace handexo {

struct WeldJointSpec : SpecOf<WeldJointSpec>, JointFrames {
    static constexpr const char* kTypeName = "WeldJoint";
};

class WeldJoint : public JointOf<WeldJointSpec> {
public:
    using JointOf::JointOf;
    void addToSystem(SystemBuilder& builder) const override;
    static std::shared_ptr<const AttributeTable> attributes();
};

}  // namespace handexo
