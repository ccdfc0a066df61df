#include <gtest/gtest.h>

#include "DeviceTestUtil.h"
#include "handexo/core/ModelOutputs.h"
#include "handexo/core/StateVariables.h"
#include "handexo/core/SystemBuilder.h"
#include "handexo/devices/LoadCell.h"

using namespace handexo;

namespace {
std::string sensorModel(const std::string& sensor) {
    return test::modelXml(
        "<Body name=\"ring\" mass=\"0.03\" inertia=\"1e-5 1e-5 1e-5 0 0 0\"/>\n"
        "<WeldJoint name=\"w\" parent=\"ground\" child=\"ring\"/>\n"
        "<Body name=\"finger\" mass=\"0.0155\" center_of_mass=\"0.02 0 0\" "
        "inertia=\"6.5e-7 2.9e-6 2.8e-6 0 0 0\"/>\n"
        "<PinJoint name=\"mcp\" parent=\"ground\" child=\"finger\" axis=\"0 0 1\"/>\n"
        "<RingBushing name=\"bushing\" ring_body=\"ring\" finger_body=\"finger\" "
        "ring_location=\"0.03 0 0\"/>\n" +
        sensor);
}
}  // namespace

TEST(LoadCell, ReadsTheRingForceInItsOwnFrame) {
    const auto r = test::deviceRegistry();
    Model m(readModelString(sensorModel("<LoadCell name=\"cell\" bushing=\"bushing\" "
                                        "orientation_deg=\"180 0 0\" bias=\"0.1 0.2 0.3\"/>"),
                            r),
            r);
    const auto cell = m.findComponentAs<LoadCell>("cell")->bind(m);
    const auto bushing = m.findComponentAs<RingBushing>("bushing")->bind(m);
    SimTK::State s = m.initialState();
    s.updQ()[0] = -0.02;  // extension: the finger pulls the ring toward -y of the ring frame
    m.system().realize(s, SimTK::Stage::Velocity);
    const Vec3 fRing = bushing.calcOutputs(s).forceInRing;
    const Vec3 f = cell.calcForce(s);
    // turned 180 deg about x: y and z change sign
    EXPECT_DOUBLE_EQ(f[0], fRing[0]);
    EXPECT_NEAR(f[1], -fRing[1], 1e-15);
    EXPECT_NEAR(f[2], -fRing[2], 1e-15);
    EXPECT_GT(f[1], 0);
    const Vec3 reading = cell.calcReading(s, 7);
    for (int i = 0; i < 3; ++i) EXPECT_DOUBLE_EQ(reading[i], f[i] + 0.1 * (i + 1));
}

TEST(LoadCell, NoiseIsRepeatableZeroMeanWithTheGivenSpread) {
    const auto r = test::deviceRegistry();
    auto cellWith = [&](int seed) {
        return sensorModel(
            "<LoadCell name=\"cell\" bushing=\"bushing\" noise=\"0.01 0.02 0.05\" "
            "seed=\"" +
            std::to_string(seed) + "\"/>");
    };
    Model a(readModelString(cellWith(3), r), r), b(readModelString(cellWith(3), r), r),
        c(readModelString(cellWith(4), r), r);
    const auto na = a.findComponentAs<LoadCell>("cell")->bind(a);
    const auto nb = b.findComponentAs<LoadCell>("cell")->bind(b);
    const auto nc = c.findComponentAs<LoadCell>("cell")->bind(c);
    EXPECT_EQ(na.noiseOf(12345), nb.noiseOf(12345));
    EXPECT_NE(na.noiseOf(12345), nc.noiseOf(12345));
    const int n = 20000;
    Vec3 mean{}, square{};
    for (int k = 0; k < n; ++k) {
        const Vec3 e = na.noiseOf(k);
        for (int i = 0; i < 3; ++i) {
            mean[i] += e[i] / n;
            square[i] += e[i] * e[i] / n;
        }
    }
    const Vec3 sigma{0.01, 0.02, 0.05};
    for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(mean[i], 0, 4 * sigma[i] / std::sqrt(n));
        EXPECT_NEAR(std::sqrt(square[i]), sigma[i], 0.03 * sigma[i]);
    }
    EXPECT_DOUBLE_EQ(na.samplePeriod(), 1.0 / 155);
}

TEST(LoadCell, MustNameARingBushing) {
    const auto r = test::deviceRegistry();
    EXPECT_NE(
        test::inputErrorOf([&] {
            Model m(readModelString(sensorModel("<LoadCell name=\"cell\" bushing=\"mcp\"/>"), r,
                                    "s.xml"),
                    r);
        })
            .find("s.xml:7: error: LoadCell 'cell': bushing 'mcp' names no RingBushing ('mcp' "
                  "is a PinJoint)"),
        std::string::npos);
}

TEST(LoadCell, OutputsAreItsReadingsInTheSensorFrame) {
    const auto r = test::deviceRegistry();
    Model m(readModelString(sensorModel("<LoadCell name=\"cell\" bushing=\"bushing\" "
                                        "bias=\"0.1 0.2 0.3\" noise=\"0.05 0.05 0.05\" "
                                        "sample_rate=\"100\"/>"),
                            r),
            r);
    const auto cell = m.findComponentAs<LoadCell>("cell")->bind(m);
    SimTK::State s = m.initialState();
    s.updQ()[0] = -0.02;
    s.setTime(0.034);  // sample round(3.4) = 3
    m.system().realize(s, SimTK::Stage::Velocity);
    double force[3], reading[3], deflection[3];
    bindOutput(m, "cell.force", {}, "", "").calc(s, force);
    bindOutput(m, "cell.reading", {}, "", "").calc(s, reading);
    bindOutput(m, "cell.deflection", {}, "", "").calc(s, deflection);
    const Vec3 expected = cell.calcReading(s, 3), f = cell.calcForce(s), d = cell.calcDeflection(s);
    for (int i = 0; i < 3; ++i) {
        EXPECT_EQ(force[i], f[i]);
        EXPECT_EQ(reading[i], expected[i]);
        EXPECT_EQ(deflection[i], d[i]);
    }
    EXPECT_NE(reading[0], force[0] + 0.1);  // noise
}
