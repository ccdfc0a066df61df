#pragma once
/// \file
/// A one-degree-of-freedom rotation of the child about `axis` (a direction in the joint frame F,
/// through F's origin). Coordinate: the rotation angle, rad, right-handed about `axis`.

#include "handexo/base/PhysicalLimits.h"
#include "handexo/core/Joint.h"

namespace handexo {

class BodyFrame;

struct PinJointSpec : SpecOf<PinJointSpec>, JointFrames, CoordinateFields {
    static constexpr const char* kTypeName = "PinJoint";
    Vec3 axis{0, 0, 1};  ///< rotation axis in F (normalised when built)
};

class PinJoint : public JointOf<PinJointSpec> {
public:
    using JointOf::JointOf;
    void validate(Diagnostics& diagnostics) const override;
    void addToSystem(SystemBuilder& builder) const override;
    std::string coordinateName() const;
    std::vector<std::string> providedCoordinates() const override { return {coordinateName()}; }
    /// Builds the child as a geared follower (BodyFrame.h) instead of a mobilized body: it turns
    /// about this joint's axis by `ratio` times coordinate `driver`, which must already be built.
    /// Called by a reduced GearTrain, which declared the coordinate in prepare(); addToSystem()
    /// then builds nothing. Returns the follower's frame.
    const BodyFrame& addAsGearFollower(SystemBuilder& builder, const std::string& driver,
                                       double ratio) const;

    static std::shared_ptr<const AttributeTable> attributes();
    /// value and speed of each coordinate, addressed COORDINATE.value, COORDINATE.speed.
    static std::shared_ptr<const OutputTable> outputs();
};

namespace detail {
/// Adds the coordinate attributes with an optional prefix ("first_", "second_").
template <class S>
void addCoordinateAttributes(AttributeTable& t, const std::string& prefix,
                             std::string S::*coordinate, double S::*rangeMin, double S::*rangeMax,
                             double S::*defaultValue) {
    t.text<S>(prefix + "coordinate", coordinate).doc("coordinate name (default: the joint name)");
    const Bounds angles = Bounds::within(limits::kAngle);
    t.angle<S>(prefix + "range_min", rangeMin)
        .bounds(angles)
        .doc("lower end of the anatomical range");
    t.angle<S>(prefix + "range_max", rangeMax)
        .bounds(angles)
        .doc("upper end of the anatomical range");
    t.angle<S>(prefix + "default_value", defaultValue).bounds(angles).doc("initial value");
}
/// Reports a range that is empty or a default outside it.
void checkRange(const Component& c, Diagnostics& d, const std::string& prefix, double lo, double hi,
                double value);
}  // namespace detail

}  // namespace handexo
