// Fibre kinematics and forces: fixed-width pennation, rigid and compliant tendons.

#include <gtest/gtest.h>

#include <cmath>

#include "handexo/muscles/MuscleFiber.h"

namespace handexo {
namespace {

HillMuscleSpec exampleMuscle() {
    HillMuscleSpec m;
    m.name = "m";
    m.max_isometric_force = 60;
    m.optimal_fiber_length = 0.08;
    m.tendon_slack_length = 0.25;
    m.pennation_angle = 0.12;
    return m;
}

// path length at which a rigid-tendon fibre has normalised length l
double pathLengthAt(const HillMuscleSpec& m, double l) {
    const double h = m.optimal_fiber_length * std::sin(m.pennation_angle);
    const double lM = l * m.optimal_fiber_length;
    return m.tendon_slack_length + std::sqrt(lM * lM - h * h);
}

TEST(MuscleFiber, RigidTendonKeepsThePennationHeight) {
    const HillMuscleSpec m = exampleMuscle();
    const double h = m.optimal_fiber_length * std::sin(m.pennation_angle);
    for (double L : {0.29, 0.31, 0.33, 0.36}) {
        const FiberState f = calcRigidTendonFiberState(m, L, 0);
        EXPECT_NEAR(f.fiberLength * std::sin(f.pennationAngle), h, 1e-15);
        EXPECT_NEAR(f.fiberLength * f.cosPennation, L - m.tendon_slack_length, 1e-15);
        EXPECT_DOUBLE_EQ(f.tendonLength, m.tendon_slack_length);
        EXPECT_FALSE(f.slack);
    }
    // at l_opt the pennation is alpha0
    const FiberState f = calcRigidTendonFiberState(m, pathLengthAt(m, 1.0), 0);
    EXPECT_NEAR(f.normalizedFiberLength, 1.0, 1e-14);
    EXPECT_NEAR(f.pennationAngle, m.pennation_angle, 1e-12);
}

TEST(MuscleFiber, RigidFiberVelocityIsTheRateOfTheFiberLength) {
    const HillMuscleSpec m = exampleMuscle();
    const double L = 0.33, v = -0.05, dt = 1e-7;
    const FiberState f = calcRigidTendonFiberState(m, L, v);
    const double rate = (calcRigidTendonFiberState(m, L + v * dt, v).fiberLength -
                         calcRigidTendonFiberState(m, L - v * dt, v).fiberLength) /
                        (2 * dt);
    EXPECT_NEAR(f.fiberVelocity, rate, 1e-9);
    EXPECT_NEAR(f.normalizedFiberVelocity,
                f.fiberVelocity / (m.optimal_fiber_length * m.max_contraction_velocity), 1e-15);
}

TEST(MuscleFiber, MaxForceIsF0CosAlphaAtOptimalLengthAndRest) {
    const HillMuscleSpec m = exampleMuscle();
    const double L = pathLengthAt(m, 1.0);
    EXPECT_NEAR(calcMaxActiveForce(m, L, 0), m.max_isometric_force * std::cos(m.pennation_angle),
                1e-10);
    // less when shortening, more when lengthening, nothing at the maximum shortening speed
    EXPECT_LT(calcMaxActiveForce(m, L, -0.01), calcMaxActiveForce(m, L, 0));
    EXPECT_GT(calcMaxActiveForce(m, L, 0.01), calcMaxActiveForce(m, L, 0));
    const double vMax = m.optimal_fiber_length * m.max_contraction_velocity;
    EXPECT_NEAR(calcMaxActiveForce(m, L, -vMax / std::cos(m.pennation_angle)), 0, 1e-9);
    // less away from l_opt on either side
    EXPECT_LT(calcMaxActiveForce(m, pathLengthAt(m, 0.8), 0), calcMaxActiveForce(m, L, 0));
    EXPECT_LT(calcMaxActiveForce(m, pathLengthAt(m, 1.2), 0), calcMaxActiveForce(m, L, 0));
}

TEST(MuscleFiber, RigidTensionIsActivePlusPassive) {
    const HillMuscleSpec m = exampleMuscle();
    const double L = pathLengthAt(m, 1.3);  // passive force engaged
    const FiberState f = calcRigidTendonFiberState(m, L, 0);
    const double passive = calcPassiveForceAlongTendon(m, f);
    EXPECT_GT(passive, 0);
    EXPECT_NEAR(calcTension(m, L, 0, 0), passive, 1e-12);
    // linear in activation at rest: T(a) = a Fmax + passive
    for (double a : {0.2, 0.5, 1.0})
        EXPECT_NEAR(calcTension(m, L, 0, a), a * calcMaxActiveForce(m, L, 0) + passive, 1e-10);
    // no passive force below l_opt
    EXPECT_EQ(calcPassiveForceAlongTendon(m, calcRigidTendonFiberState(m, pathLengthAt(m, 0.9), 0)),
              0.0);
}

TEST(MuscleFiber, SlackPathCarriesNoForce) {
    HillMuscleSpec m = exampleMuscle();
    for (double alpha : {0.0, 0.12}) {
        m.pennation_angle = alpha;
        const double L = m.tendon_slack_length - 0.01;
        EXPECT_TRUE(calcRigidTendonFiberState(m, L, 0).slack);
        EXPECT_EQ(calcTension(m, L, 0, 1.0), 0.0);
        EXPECT_EQ(calcMaxActiveForce(m, L, 0), 0.0);
        m.tendon = HillMuscleSpec::kCompliant;
        EXPECT_TRUE(calcEquilibriumFiberState(m, L, 0, 1).slack);
        EXPECT_EQ(calcTension(m, L, 0, 1.0), 0.0);
        m.tendon = HillMuscleSpec::kRigid;
    }
}

TEST(MuscleFiber, CompliantEquilibriumBalancesFiberAndTendon) {
    HillMuscleSpec m = exampleMuscle();
    m.tendon = HillMuscleSpec::kCompliant;
    for (double l : {0.7, 1.0, 1.3}) {
        for (double a : {0.0, 0.3, 1.0}) {
            const double L = pathLengthAt(m, l);
            const FiberState f = calcEquilibriumFiberState(m, L, 0, a);
            const double fibre = (a * calcActiveForceLength(f.normalizedFiberLength, m) +
                                  calcPassiveForceLength(f.normalizedFiberLength, m)) *
                                 f.cosPennation;
            const double tendon = calcTendonForceLength(f.tendonStrain, m);
            EXPECT_NEAR(fibre, tendon, 1e-9) << "l " << l << " a " << a;
            EXPECT_NEAR(f.fiberLength * f.cosPennation + f.tendonLength, L, 1e-15);
            EXPECT_GE(f.tendonStrain, 0);
            EXPECT_LE(f.tendonStrain, 1.5 * m.fmax_tendon_strain);
            EXPECT_NEAR(calcTension(m, L, 0, a), m.max_isometric_force * tendon, 1e-9);
        }
    }
}

TEST(MuscleFiber, CompliantTendonTakesStretchUnderLoad) {
    HillMuscleSpec m = exampleMuscle();
    m.tendon = HillMuscleSpec::kCompliant;
    const double L = pathLengthAt(m, 1.0);
    const FiberState relaxed = calcEquilibriumFiberState(m, L, 0, 0);
    const FiberState active = calcEquilibriumFiberState(m, L, 0, 1);
    EXPECT_GT(active.tendonLength, relaxed.tendonLength);
    EXPECT_LT(active.fiberLength, relaxed.fiberLength);
    // less tension than a rigid tendon at the same path length (the fibre shortened onto fL)
    m.tendon = HillMuscleSpec::kRigid;
    EXPECT_LT(calcTension(m, L, 0, 1), calcMaxActiveForce(m, L, 0) + 1e-9);
}

TEST(MuscleFiber, CompliantTendsToRigidAsTheTendonStiffens) {
    HillMuscleSpec m = exampleMuscle();
    m.tendon = HillMuscleSpec::kCompliant;
    m.fmax_tendon_strain = 1e-7;
    const double L = pathLengthAt(m, 1.1);
    const FiberState rigid = calcRigidTendonFiberState(m, L, 0);
    const FiberState compliant = calcEquilibriumFiberState(m, L, 0, 1);
    EXPECT_NEAR(compliant.fiberLength, rigid.fiberLength, 1e-7);
    HillMuscleSpec r = m;
    r.tendon = HillMuscleSpec::kRigid;
    EXPECT_NEAR(calcTension(m, L, 0, 1), calcTension(r, L, 0, 1), 1e-3);
}

TEST(MuscleFiber, CompliantFiberVelocityIsQuasiStatic) {
    HillMuscleSpec m = exampleMuscle();
    m.tendon = HillMuscleSpec::kCompliant;
    const double L = pathLengthAt(m, 1.05), v = 0.02, dt = 1e-5;
    const FiberState f = calcEquilibriumFiberState(m, L, v, 0.6);
    const double rate = (calcEquilibriumFiberState(m, L + v * dt, v, 0.6).fiberLength -
                         calcEquilibriumFiberState(m, L - v * dt, v, 0.6).fiberLength) /
                        (2 * dt);
    EXPECT_NEAR(f.fiberVelocity, rate, 1e-8);
    // the tendon takes part of the stretch
    EXPECT_LT(f.fiberVelocity, v);
    EXPECT_GT(f.fiberVelocity, 0);
}

TEST(MuscleFiber, FiberStateFollowsTheTendonMode) {
    HillMuscleSpec m = exampleMuscle();
    const double L = pathLengthAt(m, 1.0);
    EXPECT_EQ(calcFiberState(m, L, 0, 1).tendonLength, m.tendon_slack_length);
    m.tendon = HillMuscleSpec::kCompliant;
    EXPECT_GT(calcFiberState(m, L, 0, 1).tendonLength, m.tendon_slack_length);
}

}  // namespace
}  // namespace handexo
