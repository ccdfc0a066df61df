// Muscle paths with wraps through the component model: OpenSim's single-surface cases (README
// 3.2 and 3.3 of shared/reference/opensim), moment arms against -dL/dq per surface, and the
// muscle's force against its moment arms and its lengthening speed.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "MuscleTestSupport.h"
#include "PathWrapRange.h"
#include "handexo/muscles/HillMuscle.h"
#include "handexo/muscles/MusclePath.h"

namespace handexo {
namespace {

using test::number;

std::string vec(const SimTK::Vec3& v) {
    return number(v[0]) + " " + number(v[1]) + " " + number(v[2]);
}

// one body on a pin; a muscle from `origin` on ground to `insertion` on the body, over `wraps`
// (elements given whole, named w0, w1, ...)
struct PinnedPath {
    SimTK::Vec3 pinLocation{0}, axis{0, 0, 1}, origin, insertion;
    std::vector<std::string> wraps;
    std::string massProperties =
        R"(mass="1" center_of_mass="-0.5 0 0" inertia="0.1 0.1 0.01 0 0 0")";

    std::string xml() const {
        std::string x = "<handexo version=\"1\">\n  <Body name=\"arm\" " + massProperties +
                        "/>\n  <PinJoint name=\"pin\" parent=\"ground\" child=\"arm\" "
                        "location_in_parent=\"" +
                        vec(pinLocation) + "\" location_in_child=\"" + vec(pinLocation) +
                        "\" axis=\"" + vec(axis) +
                        "\" coordinate=\"q\" range_min=\"-7\" "
                        "range_max=\"7\"/>\n";
        for (const std::string& w : wraps) x += "  " + w + "\n";
        x += "  <HillMuscle name=\"m\" max_isometric_force=\"100\" optimal_fiber_length=\"0.1\" "
             "tendon_slack_length=\"0.1\">\n    <PathPoint body=\"ground\" location=\"" +
             vec(origin) + "\"/>\n    <PathPoint body=\"arm\" location=\"" + vec(insertion) +
             "\"/>\n";
        for (std::size_t k = 0; k < wraps.size(); ++k)
            x += "    <PathWrap wrap=\"w" + std::to_string(k) + "\"/>\n";
        return x + "  </HillMuscle>\n</handexo>\n";
    }
};

using Built = test::OneCoordinatePath;

bool wraps(const PathGeometry& g) {
    for (const PathPointTag& t : g.tags)
        if (t.kind == WrappedPointKind::TangentPoint1) return true;
    return false;
}

std::string surfaceElement(const std::string& type, const std::string& size,
                           const SimTK::Vec3& rotation, const std::string& quadrant,
                           const std::string& body = "ground") {
    return "<" + type + " name=\"w0\" body=\"" + body + "\" " + size + " xyz_body_rotation=\"" +
           vec(rotation) + "\" quadrant=\"" + quadrant + "\"/>";
}

// README 3.2 (opensim-core OpenSim/Tests/Wrapping/testGeometryPathWrapping.cpp at
// 0435b081dc383498e217f92ca63bb97616145c14): a body of mass 1 (centre of mass (-0.5, 0, 0),
// inertia 0.1 0.1 0.01) pinned about z at the origin, a surface of radius 0.5 on ground at the
// origin, a path from (0.4, 0.5, 0) on ground to (-0.5, 0.5, 0) on the body. For q = i pi / 2000,
// i = 0 ... 1000: length 0.9 + 0.5 q within 1e-6, moment arm -0.5 within 1e-4.
void expectPerpendicularPath(const std::string& type, const std::string& size,
                             const SimTK::Vec3& rotation, const std::string& quadrant) {
    PinnedPath p;
    p.origin = {0.4, 0.5, 0};
    p.insertion = {-0.5, 0.5, 0};
    p.wraps = {surfaceElement(type, size, rotation, quadrant)};
    const Built b(p.xml());
    const double h = 1e-4;
    double worstLength = 0, worstArm = 0, worstDerivative = 0;
    for (int i = 0; i <= 1000; ++i) {
        const double q = i * SimTK::Pi / 2000;
        const PathGeometry g = b.geometry(q);
        worstLength = std::max(worstLength, std::abs(g.length - (0.9 + 0.5 * q)));
        worstArm = std::max(worstArm, std::abs(g.momentArms[0] + 0.5));
        const double dLdq = (b.length(q + h) - b.length(q - h)) / (2 * h);
        worstDerivative = std::max(worstDerivative, std::abs(-dLdq + 0.5));
    }
    const std::string name = type + " rotated " + vec(rotation) + ", quadrant " + quadrant;
    EXPECT_LT(worstLength, 1e-6) << name;
    EXPECT_LT(worstArm, 1e-4) << name;
    EXPECT_LT(worstDerivative, 1e-4) << name;
}

const SimTK::Vec3 kAboutZ[] = {
    {0, 0, 0}, {0, 0, SimTK::Pi / 2}, {0, 0, SimTK::Pi}, {0, 0, -SimTK::Pi / 2}};

TEST(WrappedMusclePath, PerpendicularPathOverACylinderIsOpenSims) {
    for (const SimTK::Vec3& r : kAboutZ)
        expectPerpendicularPath("WrapCylinder", "radius=\"0.5\" length=\"1\"", r, "all");
    expectPerpendicularPath("WrapCylinder", "radius=\"0.5\" length=\"1\"", SimTK::Vec3(0), "+y");
}

TEST(WrappedMusclePath, PerpendicularPathOverASphereIsOpenSims) {
    for (const SimTK::Vec3& r : kAboutZ)
        expectPerpendicularPath("WrapSphere", "radius=\"0.5\"", r, "all");
    for (const SimTK::Vec3& r :
         {SimTK::Vec3(0, SimTK::Pi / 2, 0), SimTK::Vec3(0, SimTK::Pi, 0),
          SimTK::Vec3(0, -SimTK::Pi / 2, 0), SimTK::Vec3(SimTK::Pi / 2, 0, 0),
          SimTK::Vec3(SimTK::Pi, 0, 0), SimTK::Vec3(-SimTK::Pi / 2, 0, 0)})
        expectPerpendicularPath("WrapSphere", "radius=\"0.5\"", r, "all");
    expectPerpendicularPath("WrapSphere", "radius=\"0.5\"", SimTK::Vec3(0), "+y");
}

TEST(WrappedMusclePath, PerpendicularPathOverARoundEllipsoidIsOpenSims) {
    for (const SimTK::Vec3& r : kAboutZ)
        expectPerpendicularPath("WrapEllipsoid", "dimensions=\"0.5 0.5 0.5\"", r, "all");
    expectPerpendicularPath("WrapEllipsoid", "dimensions=\"0.5 0.5 0.5\"", SimTK::Vec3(0), "+y");
}

TEST(WrappedMusclePath, PulleyMomentArmIsItsRadiusOnGroundAndOnTheMovingFrame) {
    // README 3.3 (testGeometryPathWrapping.cpp, "PathSpring with WrapCylinder", at 0435b08):
    // r = 0.25, off = sqrt(2) r - 0.05; the body (mass 1, inertia 0.1 0.1 0.01) pinned at the
    // ground origin through its point (-off, 0, 0); pulley1 on ground, pulley2 on the body at
    // (-off, 0, 0), both r 0.25, length 0.05; each path from (-off, 0, 0) on ground to the
    // body's origin. For q = i pi / 20, i = 0 ... 9: both moment arms +0.25 and equal lengths
    const double r = 0.25, off = std::sqrt(2.0) * r - 0.05;
    const std::string muscle =
        R"(  <HillMuscle name="M" max_isometric_force="100" optimal_fiber_length="0.1" tendon_slack_length="0.1">
    <PathPoint body="ground" location=")" +
        vec({-off, 0, 0}) + R"("/>
    <PathPoint body="arm" location="0 0 0"/>
    <PathWrap wrap="W"/>
  </HillMuscle>
)";
    auto replace = [](std::string s, const std::string& from, const std::string& to) {
        for (std::size_t i = s.find(from); i != std::string::npos; i = s.find(from, i + to.size()))
            s.replace(i, from.size(), to);
        return s;
    };
    const std::string xml =
        "<handexo version=\"1\">\n  <Body name=\"arm\" mass=\"1\" inertia=\"0.1 0.1 0.01 0 0 "
        "0\"/>\n  <PinJoint name=\"pin\" parent=\"ground\" child=\"arm\" location_in_child=\"" +
        vec({-off, 0, 0}) +
        "\" axis=\"0 0 1\" coordinate=\"q\"/>\n"
        "  <WrapCylinder name=\"pulley1\" body=\"ground\" radius=\"0.25\" length=\"0.05\"/>\n"
        "  <WrapCylinder name=\"pulley2\" body=\"arm\" translation=\"" +
        vec({-off, 0, 0}) + "\" radius=\"0.25\" length=\"0.05\"/>\n" +
        replace(replace(muscle, "\"M\"", "\"path1\""), "\"W\"", "\"pulley1\"") +
        replace(replace(muscle, "\"M\"", "\"path2\""), "\"W\"", "\"pulley2\"") + "</handexo>\n";
    const Registry reg = test::muscleRegistry();
    const auto model = test::buildModel(xml, reg);
    const MusclePath path1 = model->findComponentAs<HillMuscle>("path1")->bindPath(*model);
    const MusclePath path2 = model->findComponentAs<HillMuscle>("path2")->bindPath(*model);
    for (int i = 0; i < 10; ++i) {
        SimTK::State s = model->initialState();
        test::setCoordinate(*model, s, "q", i * SimTK::Pi / 20);
        model->system().realize(s, SimTK::Stage::Position);
        PathGeometry g1, g2;
        path1.calcGeometry(s, g1, false);
        path2.calcGeometry(s, g2, false);
        EXPECT_NEAR(g1.momentArms[0], r, 1e-10) << "i = " << i;
        EXPECT_NEAR(g2.momentArms[0], r, 1e-10) << "i = " << i;
        EXPECT_NEAR(g1.length, g2.length, 2 * SimTK::Eps) << "i = " << i;
    }
}

// a path from P on ground to S on a body turning about a skew axis, over a surface at the
// origin (on ground or on the body): WrappedPathTest's envelope case, built as a model
PinnedPath skewPath(const std::string& wrapElement) {
    PinnedPath p;
    p.pinLocation = {0.01, -0.02, 0.005};
    p.axis = SimTK::Vec3(0.3, -0.5, 0.8) / SimTK::Vec3(0.3, -0.5, 0.8).norm();
    p.origin = {0.06, 0.04, 0.05};
    p.insertion = {-0.05, -0.03, -0.06};
    p.massProperties = R"(mass="0.1" inertia="1e-4 1e-4 1e-4 0 0 0")";
    p.wraps = {wrapElement};
    return p;
}

struct SurfaceCase {
    std::string name, type, size, quadrant;
    double tolerance;  // |r + dL/dq|, m
};

// the surfaces: exact geodesics for the sphere and the cylinder; the ellipsoid's 1 mm polyline
// and plane section, and the torus's local cylinder, are not exactly stationary in the tangent
// points (docs/wrapping-notes.md)
const SurfaceCase kSurfaces[] = {
    {"sphere", "WrapSphere", "radius=\"0.03\"", "all", 1e-9},
    {"cylinder", "WrapCylinder", "radius=\"0.03\" length=\"0.2\"", "all", 1e-9},
    {"cylinder -x", "WrapCylinder", "radius=\"0.03\" length=\"0.2\"", "-x", 1e-9},
    {"round ellipsoid", "WrapEllipsoid", "dimensions=\"0.03 0.03 0.03\"", "all", 1e-5},
    {"triaxial ellipsoid", "WrapEllipsoid", "dimensions=\"0.035 0.02 0.025\"", "all", 3e-3},
    {"torus", "WrapTorus", "inner_radius=\"0.02\" outer_radius=\"0.045\"", "all", 3e-5},
};

TEST(WrappedMusclePath, MomentArmsAreMinusTheLengthsDerivativePerSurface) {
    const double h = 1e-6;
    for (const SurfaceCase& c : kSurfaces)
        for (const char* body : {"ground", "arm"}) {
            const Built b(
                skewPath(surfaceElement(c.type, c.size, {0.2, 0.1, -0.3}, c.quadrant, body)).xml());
            int wrapped = 0;
            for (double q : {-0.2, -0.1, 0.0, 0.1, 0.2, 0.3}) {
                const PathGeometry g = b.geometry(q);
                wrapped += wraps(g);
                const double dLdq = (b.length(q + h) - b.length(q - h)) / (2 * h);
                EXPECT_NEAR(g.momentArms[0], -dLdq, c.tolerance)
                    << c.name << " on " << body << ", q = " << q;
            }
            EXPECT_GE(wrapped, 4) << c.name << " on " << body;
        }
}

// the generalized forces of the muscle's force element alone at tension `tension`
SimTK::Vector muscleMobilityForces(const Model& model, SimTK::State s, double tension) {
    model.findComponentAs<HillMuscle>("m")->bindTension(model).set(s, tension);
    model.system().realize(s, SimTK::Stage::Velocity);
    return test::muscleGeneralizedForces(model, s, "m");
}

TEST(WrappedMusclePath, ForceIsTensionTimesMomentArmAndItsPowerMinusTensionTimesSpeed) {
    const double T = 12.5;
    for (const SurfaceCase& c : kSurfaces)
        for (const char* body : {"ground", "arm"}) {
            const Built b(
                skewPath(surfaceElement(c.type, c.size, {0.2, 0.1, -0.3}, c.quadrant, body)).xml());
            for (double q : {-0.1, 0.1, 0.2}) {
                const double u = 1.7;
                const SimTK::State s = b.at(q, u);
                PathGeometry g;
                b.path.calcGeometry(s, g, true);
                const SimTK::Vector Q = muscleMobilityForces(*b.model, s, T);
                EXPECT_NEAR(Q[0], T * g.momentArms[0], 1e-12 * T) << c.name << " on " << body;
                // power balance: Q . u = -T dL/dt, and dL/dt = -r u on a pin
                EXPECT_NEAR(Q[0] * u, -T * g.lengtheningSpeed, 1e-12 * T) << c.name;
                EXPECT_NEAR(g.lengtheningSpeed, b.path.calcLengtheningSpeed(s), 1e-15) << c.name;
                EXPECT_NEAR(g.lengtheningSpeed, -g.momentArms[0] * u, 1e-12) << c.name;
            }
        }
}

TEST(WrappedMusclePath, TheLengthTheViewerDrawsIsTheWrappedLength) {
    // the points run over the surface at most 5 degrees apart: their polyline falls short of
    // the arc by at most R (d - 2 sin(d / 2)) per step
    const Built b(skewPath(surfaceElement("WrapCylinder", "radius=\"0.03\" length=\"0.2\"",
                                          {0.2, 0.1, -0.3}, "all"))
                      .xml());
    const PathGeometry g = b.geometry(0.1);
    ASSERT_TRUE(wraps(g));
    double polyline = 0;
    for (std::size_t k = 1; k < g.points.size(); ++k) {
        double d2 = 0;
        for (int i = 0; i < 3; ++i) d2 += std::pow(g.points[k][i] - g.points[k - 1][i], 2);
        polyline += std::sqrt(d2);
    }
    EXPECT_LE(polyline, g.length + 1e-15);
    EXPECT_GT(polyline, g.length - 1e-5);
    EXPECT_EQ(g.directions.size(), g.points.size() - 1);
    EXPECT_EQ(g.tags.front().kind, WrappedPointKind::PathPoint);
    EXPECT_EQ(g.tags.back().index, 1);
}

TEST(WrappedMusclePath, AnInactiveWrapObjectIsIgnored) {
    PinnedPath p =
        skewPath(R"(<WrapSphere name="w0" body="ground" radius="0.03" active="false"/>)");
    const Built off(p.xml());
    p.wraps = {};
    const Built none(p.xml());
    for (double q : {-0.1, 0.2}) EXPECT_EQ(off.length(q), none.length(q));
}

TEST(WrappedMusclePath, TheSpheresMemoryChangesNothingOffItsCentre) {
    // every call starts without memory; a sphere reads its memory only for a segment through
    // its centre (sine below 1e-12), so carrying it from call to call gives the same numbers
    const PathWrap sphere(WrapSphere(0.03), SimTK::Transform());
    std::vector<PathWrap> withMemory{sphere};
    for (int i = 0; i <= 200; ++i) {
        const double q = -0.5 + i * 0.005;
        const std::vector<SimTK::Vec3> p{
            SimTK::Vec3(0.06, 0.04, 0.05),
            SimTK::Rotation(q, SimTK::UnitVec3(0.3, -0.5, 0.8)) * SimTK::Vec3(-0.05, -0.03, -0.06)};
        const WrappedPath carried = calcWrappedPath(p, withMemory);
        const WrappedPath fresh = calcWrappedPath(p, {sphere});
        EXPECT_EQ(carried.length, fresh.length) << q;
        withMemory[0].memory = carried.memory[0];
    }
}

}  // namespace
}  // namespace handexo
