// The study's time stepper: a sampled controller's events without integrator restarts, at the
// exact sample times, and as accurate as a tight RK-Merson run.

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <string>
#include <vector>

#include "StudyIntegrator.h"
#include "StudyStepper.h"
#include "handexo/base/XmlModel.h"
#include "handexo/controllers/Controller.h"
#include "handexo/core/Model.h"
#include "handexo/study/HybridStudy.h"
#include "handexo/study/StudyEdit.h"
#include "handexo/study/SummaryKeys.h"
#include "handexo/types/AllTypes.h"

using namespace handexo;
using SimTK::Event;
using SimTK::Integrator;
using SimTK::Stage;

namespace {
// every type (a Model keeps a reference to its registry)
const Registry& types() {
    static const Registry registry = allTypes();
    return registry;
}

// the paper's admittance case on the device's 155 Hz loop (m = 0.01 kg, kp = 0.5), with `edits`
ModelSpec sampledAdmittance(const std::vector<std::string>& edits = {}) {
    const Registry& r = types();
    ModelSpec spec =
        readModelFile(std::string(HANDEXO_MODELS_DIR) + "/studies/paper_admittance.xml", r);
    std::vector<std::string> all = {"controller.sample_rate=155", "controller.m=0.01",
                                    "controller.kp=0.5"};
    all.insert(all.end(), edits.begin(), edits.end());
    applyStudyEdits(r, spec, all);
    return spec;
}

StudyRun runStudy(const ModelSpec& spec) {
    Model model(spec, types());
    return HybridStudy(model).run(model.initialState());
}
double peakForce(const StudyRun& run) {
    return run.summary.at(summary_keys::kPeakRingForceZ).get<double>();
}
}  // namespace

TEST(StudyStepper, OnlyAScheduledChangeOfForcesGoesOnWithoutARestart) {
    EXPECT_FALSE(StudyStepper::restarts(Stage::Dynamics, Event::Cause::Scheduled));
    EXPECT_FALSE(StudyStepper::restarts(Stage::Report, Event::Cause::Scheduled));
    // a jump in q, u or z, or in the model, restarts, as in Simbody's TimeStepper
    EXPECT_TRUE(StudyStepper::restarts(Stage::Velocity, Event::Cause::Scheduled));
    EXPECT_TRUE(StudyStepper::restarts(Stage::Instance, Event::Cause::Scheduled));
    EXPECT_TRUE(StudyStepper::restarts(Stage::Dynamics, Event::Cause::Triggered));
    EXPECT_FALSE(StudyStepper::restarts(Stage::Report, Event::Cause::Triggered));
}

TEST(StudyStepper, HeldCommandChangesExactlyAtTheSampleTimes) {
    Model model(sampledAdmittance(), types());
    const Controller::Handle controller =
        model.findComponentAs<Controller>("controller")->bind(model);
    StudySettingsSpec settings;  // CPodes, accuracy 1e-3
    auto integrator = makeStudyIntegrator(model.system(), settings);
    StudyStepper stepper(model.system(), *integrator);
    SimTK::State start = model.initialState();
    model.system().prescribe(start);
    stepper.initialize(start);

    const double rate = 155, end = 0.1;
    std::vector<double> sampleTimes;
    double held = controller.calcReport(integrator->getState()).torque;
    int changes = 0;
    for (int frame = 1; frame <= 100; ++frame) {
        const double t = frame / 1000.0;
        while (integrator->getTime() < t) {
            const Integrator::SuccessfulStepStatus status = stepper.stepTo(t);
            const double torque = controller.calcReport(integrator->getState()).torque;
            if (status == Integrator::ReachedScheduledEvent) {
                sampleTimes.push_back(integrator->getTime());
                changes += torque != held;
            } else {
                EXPECT_EQ(torque, held) << "between samples, at t = " << integrator->getTime();
            }
            held = torque;
        }
    }
    ASSERT_EQ(sampleTimes.size(), std::size_t(std::floor(end * rate)) + 1);
    for (std::size_t k = 0; k < sampleTimes.size(); ++k)
        EXPECT_EQ(sampleTimes[k], double(k) / rate) << k;  // the double nearest k / rate
    EXPECT_GT(changes, 10);  // the admittance law moves its command at (nearly) every sample

    // Simbody's own TimeStepper restarts CPodes at every sample: more steps for the same loop
    auto restarted = makeStudyIntegrator(model.system(), settings);
    SimTK::TimeStepper simbody(model.system(), *restarted);
    simbody.initialize(start);
    for (int frame = 1; frame <= 100; ++frame) simbody.stepTo(frame / 1000.0);
    EXPECT_LT(integrator->getNumStepsTaken(), restarted->getNumStepsTaken());
}

TEST(StudyStepper, SampledRunConvergesToATightRungeKuttaMersonRun) {
    // the whole trial: its peak force is at t = 1.09 s, while the finger opens. At the shipped
    // accuracy (1e-3 per step) CPodes without restarts is 0.105 % above RK-Merson at 1e-8 on the
    // hand with Lee's wraps (0.091 % without them), and it stays within 0.09-0.10 % down to 2e-4;
    // at 1e-5 it is 0.010 % off, at 1e-6 0.0001 %: the run converges to the reference
    const double reference = peakForce(
        runStudy(sampledAdmittance({"study.integrator=rk_merson", "study.accuracy=1e-8"})));
    const double shipped = peakForce(runStudy(sampledAdmittance()));
    EXPECT_NEAR(shipped, reference, 2e-3 * std::abs(reference));
    const double tight = peakForce(runStudy(sampledAdmittance({"study.accuracy=1e-5"})));
    EXPECT_NEAR(tight, reference, 2e-4 * std::abs(reference));
    std::cout << "[ report ] peak ring force: RK-Merson 1e-8 " << reference << " N, CPodes 1e-3 "
              << shipped << " N (" << 100 * (shipped / reference - 1) << " %), CPodes 1e-5 "
              << tight << " N (" << 100 * (tight / reference - 1) << " %)\n";
}

TEST(StudyStepper, RestartsWhereTheIntegratorCannotGoOnWithoutIt) {
    // CPodes at 1e-8 fails its error test after the fourth sample (t = 4 / 155 s) unless it is
    // restarted there: the postponed restart lets the run finish, and agree with RK-Merson
    const StudyRun run = runStudy(sampledAdmittance({"study.accuracy=1e-8", "study.duration=0.1"}));
    EXPECT_EQ(run.summary.at(summary_keys::kStatus), "ok") << run.summary.at(summary_keys::kMessage);
    const StudyRun reference = runStudy(sampledAdmittance(
        {"study.integrator=rk_merson", "study.accuracy=1e-8", "study.duration=0.1"}));
    EXPECT_NEAR(peakForce(run), peakForce(reference), 1e-6 * std::abs(peakForce(reference)));
}
