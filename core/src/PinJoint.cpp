#include "handexo/core/PinJoint.h"

#include "handexo/core/JointFrames.h"
#include "handexo/core/SystemBuilder.h"

namespace handexo {

std::shared_ptr<const AttributeTable> PinJoint::attributes() {
    auto t = AttributeTable::forRecord<PinJointSpec>();
    detail::addJointFrameAttributes<PinJointSpec>(*t);
    t->direction<PinJointSpec>("axis", &PinJointSpec::axis).doc("rotation axis in the joint frame");
    detail::addCoordinateAttributes<PinJointSpec>(
        *t, "", &PinJointSpec::coordinate, &PinJointSpec::range_min, &PinJointSpec::range_max,
        &PinJointSpec::default_value);
    return t;
}

namespace detail {
void checkRange(const Component& c, Diagnostics& d, const std::string& prefix, double lo, double hi,
                double value) {
    if (!(lo < hi)) {
        c.error(d, prefix + "range_min must be below " + prefix + "range_max (got " +
                       std::to_string(lo) + " >= " + std::to_string(hi) + " rad)");
    } else if (value < lo || value > hi) {
        c.error(d, prefix + "default_value " + std::to_string(value) + " rad is outside [" +
                       std::to_string(lo) + ", " + std::to_string(hi) + "] rad");
    }
}
}  // namespace detail

void PinJoint::validate(Diagnostics& diagnostics) const {
    detail::checkRange(*this, diagnostics, "", spec().range_min, spec().range_max,
                       spec().default_value);
}

std::string PinJoint::coordinateName() const {
    return spec().coordinate.empty() ? name() : spec().coordinate;
}

void PinJoint::addToSystem(SystemBuilder& builder) const {
    const auto& s = spec();
    // Simbody's pin turns about the z axis of its inboard frame: align that z with `axis`
    const SimTK::Transform X_PF = jointFrameInParent(s);
    const SimTK::Rotation R_FZ(SimTK::UnitVec3(toVec3(s.axis)), SimTK::ZAxis);
    const SimTK::Transform X_PZ(X_PF.R() * R_FZ, X_PF.p());
    // the child frame has F's orientation at q = 0: R_BZ = R_FB^T * R_FZ with R_FB = identity
    const SimTK::Transform X_BZ(R_FZ, toVec3(s.location_in_child));
    SimTK::MobilizedBody::Pin pin(builder.updBody(s.parent), X_PZ, childBody().massProperties(),
                                  X_BZ);
    pin.setDefaultAngle(s.default_value);
    builder.addBody(s.child, pin.getMobilizedBodyIndex());
    builder.addCoordinate({coordinateName(), name(), pin.getMobilizedBodyIndex(), 0, s.range_min,
                           s.range_max, s.default_value});
}

}  // namespace handexo
