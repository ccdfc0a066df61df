#include "handexo/core/Body.h"

#include <Eigen/Eigenvalues>

#include "handexo/core/SystemBuilder.h"

namespace handexo {

std::shared_ptr<const AttributeTable> Body::attributes() {
    auto t = AttributeTable::forRecord<BodySpec>();
    t->real("mass", &BodySpec::mass)
        .unit("kg")
        .bounds(Bounds::nonNegative())
        .required()
        .doc("mass of the body");
    t->vec3("center_of_mass", &BodySpec::center_of_mass)
        .unit("m")
        .doc("centre of mass in the body frame");
    t->inertia("inertia", &BodySpec::inertia)
        .doc("inertia about the centre of mass in the body frame: Ixx Iyy Izz Ixy Ixz Iyz");
    t->children("Geometry", &BodySpec::geometry, geometryAttributes(),
                "a shape to draw the body with (sphere, capsule, cylinder, box, ellipsoid, torus, "
                "mesh); none: a default shape");
    return t;
}

std::string inertiaProblem(const Inertia6& I) {
    bool allZero = true;
    for (double x : I) allZero = allZero && x == 0;
    if (allZero) return "";
    Eigen::Matrix3d m;
    m << I[0], I[3], I[4], I[3], I[1], I[5], I[4], I[5], I[2];
    const Eigen::Vector3d principal =
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(m).eigenvalues();
    if (principal.minCoeff() <= 0)
        return "must be positive definite (principal moments " + std::to_string(principal[0]) +
               ", " + std::to_string(principal[1]) + ", " + std::to_string(principal[2]) + ")";
    const double tolerance = 1e-9 * principal.maxCoeff();
    if (principal[0] + principal[1] < principal[2] - tolerance)
        return "violates the triangle inequality (I1 + I2 >= I3) of a rigid body";
    return "";
}

void Body::validate(Diagnostics& diagnostics) const {
    const std::string problem = inertiaProblem(spec().inertia);
    if (!problem.empty()) error(diagnostics, "inertia " + problem);
    for (const GeometrySpec& g : spec().geometry)
        for (const std::string& p : geometryProblems(g))
            diagnostics.error(g.where, typeName(), name(), "<Geometry> " + p);
}

SimTK::MassProperties Body::massProperties() const {
    const auto& s = spec();
    const SimTK::Vec3 com = toVec3(s.center_of_mass);
    const SimTK::Inertia aboutCom(SimTK::Vec3(s.inertia[0], s.inertia[1], s.inertia[2]),
                                  SimTK::Vec3(s.inertia[3], s.inertia[4], s.inertia[5]));
    return SimTK::MassProperties(s.mass, com, aboutCom.shiftFromMassCenter(com, s.mass));
}

}  // namespace handexo
