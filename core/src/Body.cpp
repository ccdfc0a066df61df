#include "handexo/core/Body.h"

#include <Eigen/Eigenvalues>

#include "handexo/base/PhysicalLimits.h"
#include "handexo/core/Model.h"
#include "handexo/core/StateVariables.h"
#include "handexo/core/SystemBuilder.h"

namespace handexo {

std::shared_ptr<const AttributeTable> Body::attributes() {
    auto t = AttributeTable::forRecord<BodySpec>();
    t->real("mass", &BodySpec::mass)
        .unit("kg")
        .bounds(Bounds::zeroOr(1e-9, limits::kMass))
        .required()
        .doc("mass of the body (0: massless, with zero inertia)");
    t->vec3("center_of_mass", &BodySpec::center_of_mass)
        .unit("m")
        .bounds(Bounds::within(limits::kLength))
        .doc("centre of mass in the body frame");
    t->inertia("inertia", &BodySpec::inertia)
        .bounds(Bounds::within(limits::kInertia))
        .doc("inertia about the centre of mass in the body frame: Ixx Iyy Izz Ixy Ixz Iyz");
    t->children("Geometry", &BodySpec::geometry, geometryAttributes(),
                "a shape to draw the body with (sphere, capsule, cylinder, box, ellipsoid, torus, "
                "mesh); none: a default shape");
    return t;
}

std::shared_ptr<const OutputTable> Body::outputs() {
    auto t = std::make_shared<OutputTable>();
    t->add<Body>("position", "m", OutputStage::Position, "the body frame's origin, in ground",
                 [](const Handle& h, const SimTK::State& s) { return h.calcPosition(s); });
    t->add<Body>("orientation", "", OutputStage::Position,
                 "the body frame's orientation in ground, a unit quaternion (w, x, y, z)",
                 [](const Handle& h, const SimTK::State& s) { return h.calcOrientation(s); });
    return t;
}

Body::Handle Body::bind(const Model& model) const {
    return Handle(model.matter(), model.built().frame(name()));
}

Vec3 Body::Handle::calcPosition(const SimTK::State& state) const {
    return fromSimTK(m_frame->calcPose(*m_matter, state).p());
}

Quaternion Body::Handle::calcOrientation(const SimTK::State& state) const {
    const SimTK::Quaternion q =
        m_frame->calcPose(*m_matter, state).R().convertRotationToQuaternion();
    const double sign = q[0] < 0 ? -1 : 1;  // q and -q are the same rotation
    return {sign * q[0], sign * q[1], sign * q[2], sign * q[3]};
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
    for (const GeometrySpec& g : spec().geometry)
        for (const std::string& p : geometryProblems(g))
            diagnostics.error(g.where, typeName(), name(), "<Geometry> " + p);
    if (!problem.empty()) {
        error(diagnostics, "inertia " + problem);
        return;
    }
    bool zeroInertia = true;
    for (double x : spec().inertia) zeroInertia = zeroInertia && x == 0;
    if (spec().mass == 0 && !zeroInertia) {
        error(diagnostics,
              "mass is 0 but the inertia is not: a massless body has zero inertia (give mass > 0)");
        return;
    }
    // what Simbody checks when it builds the body (its triangle inequality and product bounds
    // have their own round-off slop), reported here rather than thrown from addToSystem
    try {
        (void)massProperties();
    } catch (const std::exception& e) {
        std::string why = e.what();
        const auto cut = why.find("Inertia");
        error(diagnostics, "mass properties that Simbody rejects (mass " +
                               std::to_string(spec().mass) +
                               " kg): " + (cut == std::string::npos ? why : why.substr(cut)));
    }
}

SimTK::MassProperties Body::massProperties() const {
    const auto& s = spec();
    const SimTK::Vec3 com = toVec3(s.center_of_mass);
    const SimTK::Inertia aboutCom(SimTK::Vec3(s.inertia[0], s.inertia[1], s.inertia[2]),
                                  SimTK::Vec3(s.inertia[3], s.inertia[4], s.inertia[5]));
    return SimTK::MassProperties(s.mass, com, aboutCom.shiftFromMassCenter(com, s.mass));
}

}  // namespace handexo
