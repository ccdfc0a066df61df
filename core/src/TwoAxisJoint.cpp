#include "handexo/core/TwoAxisJoint.h"

#include <cmath>

#include "handexo/core/JointFrames.h"

namespace handexo {

std::shared_ptr<const AttributeTable> TwoAxisJoint::attributes() {
    using S = TwoAxisJointSpec;
    auto t = AttributeTable::forRecord<S>();
    detail::addJointFrameAttributes<S>(*t);
    t->direction<S>("first_axis", &S::first_axis).doc("first rotation axis in the joint frame");
    t->direction<S>("second_axis", &S::second_axis)
        .doc("second rotation axis in the joint frame at zero coordinates");
    detail::addCoordinateAttributes<S>(*t, "first_", &S::first_coordinate, &S::first_range_min,
                                       &S::first_range_max, &S::first_default_value);
    detail::addCoordinateAttributes<S>(*t, "second_", &S::second_coordinate, &S::second_range_min,
                                       &S::second_range_max, &S::second_default_value);
    return t;
}

void TwoAxisJoint::validate(Diagnostics& diagnostics) const {
    const auto& s = spec();
    detail::checkRange(*this, diagnostics, "first_", s.first_range_min, s.first_range_max,
                       s.first_default_value);
    detail::checkRange(*this, diagnostics, "second_", s.second_range_min, s.second_range_max,
                       s.second_default_value);
    const SimTK::UnitVec3 a(toVec3(s.first_axis)), b(toVec3(s.second_axis));
    if (std::abs(SimTK::dot(a, b)) > 1 - 1e-9)
        error(diagnostics, "first_axis and second_axis are parallel");
}

std::shared_ptr<const OutputTable> TwoAxisJoint::outputs() {
    return jointOutputs<TwoAxisJoint>();
}

std::string TwoAxisJoint::firstCoordinateName() const {
    return spec().first_coordinate.empty() ? name() + "_1" : spec().first_coordinate;
}

std::string TwoAxisJoint::secondCoordinateName() const {
    return spec().second_coordinate.empty() ? name() + "_2" : spec().second_coordinate;
}

void TwoAxisJoint::addToSystem(SystemBuilder& builder) const {
    const auto& s = spec();
    const SimTK::Transform X_PF = jointFrameInParent(s);
    const SimTK::Rotation R_F1(SimTK::UnitVec3(toVec3(s.first_axis)), SimTK::ZAxis);
    const SimTK::Rotation R_F2(SimTK::UnitVec3(toVec3(s.second_axis)), SimTK::ZAxis);
    // massless frame I between the two rotations; I coincides with F at q1 = 0
    const SimTK::MassProperties massless(0, SimTK::Vec3(0), SimTK::Inertia(0));
    SimTK::MobilizedBody::Pin first(builder.updBody(s.parent),
                                    SimTK::Transform(X_PF.R() * R_F1, X_PF.p()), massless,
                                    SimTK::Transform(R_F1, SimTK::Vec3(0)));
    SimTK::MobilizedBody::Pin second(first, SimTK::Transform(R_F2, SimTK::Vec3(0)),
                                     childBody().massProperties(),
                                     SimTK::Transform(R_F2, toVec3(s.location_in_child)));
    first.setDefaultAngle(s.first_default_value);
    second.setDefaultAngle(s.second_default_value);
    builder.addBody(s.child, second.getMobilizedBodyIndex());
    builder.addCoordinate({firstCoordinateName(), name(), first.getMobilizedBodyIndex(), 0,
                           s.first_range_min, s.first_range_max, s.first_default_value});
    builder.addCoordinate({secondCoordinateName(), name(), second.getMobilizedBodyIndex(), 0,
                           s.second_range_min, s.second_range_max, s.second_default_value});
}

}  // namespace handexo
