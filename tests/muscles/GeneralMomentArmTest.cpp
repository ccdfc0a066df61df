// Moment arms about coordinates that are not on pins: the generalized force of a unit tension
// through Simbody's system Jacobian (MusclePath.h), tested on mobilizers this test builds itself:
// a function-based knee whose translations follow its angle (OpenSim's CustomJoint, README 3.6)
// and a slider.

#include <gtest/gtest.h>

#include <cmath>

#include "MuscleTestSupport.h"
#include "handexo/core/Joint.h"
#include "handexo/core/JointFrames.h"
#include "handexo/muscles/HillMuscle.h"
#include "handexo/muscles/MusclePath.h"

namespace handexo {
namespace {

// a joint of one coordinate on a mobilizer this test chooses
struct TestJointSpec : SpecOf<TestJointSpec>, JointFrames {
    static constexpr const char* kTypeName = "TestJoint";
    std::string coordinate;
    std::string mobilizer = "knee";  // knee, rotation (a function-based pin) or slider
};

class TestJoint : public JointOf<TestJointSpec> {
public:
    using JointOf::JointOf;
    std::vector<std::string> providedCoordinates() const override { return {spec().coordinate}; }
    void addToSystem(SystemBuilder& builder) const override {
        const auto& s = spec();
        const SimTK::Transform X_PF(toVec3(s.location_in_parent)),
            X_BM(toVec3(s.location_in_child));
        SimTK::MobilizedBody& parent = builder.updBody(s.parent);
        SimTK::MobilizedBodyIndex index;
        if (s.mobilizer == "slider") {
            // translation along F's x
            index = SimTK::MobilizedBody::Slider(parent, X_PF, childBody().massProperties(), X_BM)
                        .getMobilizedBodyIndex();
        } else {
            index = SimTK::MobilizedBody::FunctionBased(parent, X_PF, childBody().massProperties(),
                                                        X_BM, 1, functions(s.mobilizer == "knee"),
                                                        std::vector<std::vector<int>>(6, {0}))
                        .getMobilizedBodyIndex();
        }
        builder.addBody(s.child, index);
        builder.addCoordinate({s.coordinate, name(), index, 0, -3, 3, 0});
    }
    static std::shared_ptr<const AttributeTable> attributes() {
        using S = TestJointSpec;
        auto t = AttributeTable::forRecord<S>();
        detail::addJointFrameAttributes<S>(*t);
        t->text<S>("coordinate", &S::coordinate);
        t->text<S>("mobilizer", &S::mobilizer);
        return t;
    }

private:
    // rotations about x, y, z of F, then translations along them: a turn q about z, and (for the
    // knee) x = 0.01 q^2 - 0.005 q, y = 0.004 sin q m, as a knee's CustomJoint moves its shank
    static std::vector<const SimTK::Function*> functions(bool knee) {
        using F = SimTK::Function;
        auto zero = []() -> const F* { return new F::Constant(0, 1); };
        const F* x = knee ? new F::Polynomial(SimTK::Vector(SimTK::Vec3(0.01, -0.005, 0))) : zero();
        const F* y = knee ? new F::Sinusoid(0.004, 1) : zero();
        return {zero(), zero(), new F::Linear(SimTK::Vector(SimTK::Vec2(1, 0))), x, y, zero()};
    }
};

Registry legTypes() {
    Registry r = test::muscleRegistry();
    r.add<TestJointSpec, TestJoint>("a joint on a mobilizer of the test's",
                                    TestJoint::attributes());
    return r;
}

// a thigh (ground) and a shank on `joint`; a muscle from the thigh to the shank over `wraps`
std::string legModel(const std::string& joint, const std::string& wraps = "",
                     const std::string& pathWraps = "") {
    return R"(<handexo version="1">
  <Body name="shank" mass="2" center_of_mass="0 -0.2 0" inertia="0.02 0.002 0.02 0 0 0"/>
  )" + joint +
           "\n  " + wraps + R"(
  <HillMuscle name="m" max_isometric_force="100" optimal_fiber_length="0.1" tendon_slack_length="0.1">
    <PathPoint body="ground" location="0.03 0.1 0.002"/>
    <PathPoint body="shank" location="0.02 -0.1 -0.001"/>
    )" + pathWraps +
           R"(
  </HillMuscle>
</handexo>
)";
}

const char* kKnee =
    R"(<TestJoint name="knee" parent="ground" child="shank" coordinate="q" mobilizer="knee"/>)";
const char* kKneeWrap =
    R"(<WrapCylinder name="KneeWrap" body="ground" radius="0.03" length="0.1" quadrant="x"/>)";

// the path over the test's knee, with its moment arm and generalized force
struct Leg : test::OneCoordinatePath {
    explicit Leg(const std::string& xml) : OneCoordinatePath(xml, legTypes()) {}
    double momentArm(double q) const { return geometry(q, false).momentArms.at(0); }
    // the generalized force on q of the muscle's force element at tension T
    double generalizedForce(SimTK::State s, double T) const {
        model->findComponentAs<HillMuscle>("m")->bindTension(*model).set(s, T);
        model->system().realize(s, SimTK::Stage::Velocity);
        return test::muscleGeneralizedForces(*model, s, "m")[model->built().uIndex(s, "q")];
    }
};

// README 3.6 (opensim-core OpenSim/Simulation/Test/testMomentArms.cpp at 0435b08): the moment
// arm about a CustomJoint's angle equals -dL/dq by central differences with dq = 1e-4, within
// 1e-3 m, over [-pi/2, 0]; and the torque of a 10 N tension is the moment arm times 10.
void expectMomentArmsOfTheKnee(const Leg& leg, double tolerance) {
    const double h = 1e-6;
    for (int i = 0; i <= 10; ++i) {
        const double q = -SimTK::Pi / 2 + i * SimTK::Pi / 20;
        const double r = leg.momentArm(q);
        EXPECT_NEAR(r, -(leg.length(q + h) - leg.length(q - h)) / (2 * h), tolerance) << q;
        EXPECT_NEAR(leg.generalizedForce(leg.at(q), 10), 10 * r, 1e-12) << q;
        // power: Q u = -T dL/dt
        const double u = -2.5;
        const SimTK::State s = leg.at(q, u);
        EXPECT_NEAR(leg.generalizedForce(s, 10) * u, -10 * leg.path.calcLengtheningSpeed(s), 1e-12)
            << q;
    }
}

TEST(GeneralMomentArm, AcrossAFunctionBasedKneeTheMomentArmIsMinusTheLengthsDerivative) {
    const Leg leg(legModel(kKnee));
    ASSERT_EQ(leg.path.getCoordinateNames(), std::vector<std::string>{"q"});
    expectMomentArmsOfTheKnee(leg, 1e-9);
}

TEST(GeneralMomentArm, AcrossAFunctionBasedKneeWithAWrapToo) {
    const Leg leg(legModel(kKnee, kKneeWrap, R"(<PathWrap wrap="KneeWrap"/>)"));
    PathGeometry g;
    leg.path.calcGeometry(leg.at(-1.0), g, false);
    ASSERT_GT(g.points.size(), 2u);  // the cylinder is in the path in flexion
    expectMomentArmsOfTheKnee(leg, 1e-9);
}

TEST(GeneralMomentArm, AFunctionBasedPinGivesThePinsClosedForm) {
    const Leg general(legModel(
        R"(<TestJoint name="knee" parent="ground" child="shank" coordinate="q" mobilizer="rotation"/>)",
        kKneeWrap, R"(<PathWrap wrap="KneeWrap"/>)"));
    const Leg pin(
        legModel(R"(<PinJoint name="knee" parent="ground" child="shank" coordinate="q"/>)",
                 kKneeWrap, R"(<PathWrap wrap="KneeWrap"/>)"));
    for (double q : {-1.4, -0.7, -0.2, 0.1}) {
        EXPECT_NEAR(general.length(q), pin.length(q), 1e-15) << q;
        EXPECT_NEAR(general.momentArm(q), pin.momentArm(q), 1e-15) << q;
    }
}

TEST(GeneralMomentArm, AboutASliderTheMomentArmIsTheClosedForm) {
    // the shank slides along x: L = sqrt((0.02 - 0.03 + x)^2 + 0.2^2 + 0.003^2), r = -dL/dx
    const Leg leg(legModel(
        R"(<TestJoint name="knee" parent="ground" child="shank" coordinate="q" mobilizer="slider"/>)"));
    for (double x : {-0.1, 0.0, 0.05, 0.2}) {
        const double dx = 0.02 - 0.03 + x;
        const double L = std::sqrt(dx * dx + 0.2 * 0.2 + 0.003 * 0.003);
        EXPECT_NEAR(leg.length(x), L, 1e-15);
        EXPECT_NEAR(leg.momentArm(x), -dx / L, 1e-15) << x;
    }
}

}  // namespace
}  // namespace handexo
