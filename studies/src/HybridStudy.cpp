#include "handexo/studies/HybridStudy.h"

#include <Eigen/Dense>
#include <chrono>
#include <cmath>
#include <optional>

#include "StudyIntegrator.h"
#include "StudySummary.h"
#include "StudyWatch.h"
#include "handexo/base/ModelSpec.h"
#include "handexo/controllers/Controller.h"
#include "handexo/core/Model.h"
#include "handexo/core/SystemBuilder.h"
#include "handexo/devices/LoadCell.h"
#include "handexo/devices/Motor.h"
#include "handexo/muscles/HillMuscle.h"
#include "handexo/studies/LoadSharingProblem.h"
#include "handexo/studies/LoadSharingSettings.h"
#include "handexo/studies/LoadSharingSolverFactory.h"
#include "handexo/studies/PrescribedCoordinate.h"
#include "handexo/studies/StudySettings.h"

namespace handexo {

namespace {

// exactly one component of type T, or an InputError naming the file
template <class T>
const T& single(const Model& model, const std::string& what) {
    const auto all = model.componentsOf<T>();
    if (all.size() != 1)
        throw InputError(
            SourceLocation{model.spec().sourceFile, 0}, "", "",
            "a study needs exactly one " + what + " (found " + std::to_string(all.size()) + ")");
    return *all.front();
}

// 0 = solved, as the table documents
double statusCode(LoadSharingStatus s) {
    switch (s) {
        case LoadSharingStatus::Solved:
            return 0;
        case LoadSharingStatus::SolvedToAcceptableLevel:
            return 1;
        case LoadSharingStatus::MaxIterations:
            return 2;
        case LoadSharingStatus::Failed:
            return 3;
        case LoadSharingStatus::NotSolved:
            return 4;
    }
    return 4;
}

// The time of frame k, as the double nearest k * interval: k / (1 / interval) when the report rate
// is a whole number of hertz (1 ms: k / 1000), so that frame times and a sampled controller's
// sample times k / rate coincide exactly where they meet (k * 0.001 can be an ulp off).
double frameTime(int frame, double interval) {
    const double rate = 1.0 / interval;
    if (std::abs(rate - std::round(rate)) < 1e-9 * rate) return frame / std::round(rate);
    return frame * interval;
}

}  // namespace

struct HybridStudy::Parts {
    const Model* model = nullptr;
    std::optional<StudySettingsSpec> settings;
    std::optional<LoadSharingSettingsSpec> sharing;
    const Controller* controller = nullptr;
    const Motor* motor = nullptr;
    const LoadCell* cell = nullptr;
    std::vector<const HillMuscle*> muscles;
    std::vector<std::string> coordinates;    // load-sharing coordinates
    std::vector<SimTK::UIndex> coordinateU;  // their u slots
    std::vector<bool> lagged;                // muscle pulls on a free body
    std::vector<bool> flexor;                // muscle's MCP flexion moment arm > 0 at the start
    std::string driven;                      // the first prescribed coordinate (mcp_flexion)
};

HybridStudy::HybridStudy(const Model& model) : HybridStudy(model, model.spec()) {}

HybridStudy::HybridStudy(const Model& model, const ModelSpec& settings)
    : m_parts(std::make_unique<Parts>()) {
    Parts& p = *m_parts;
    p.model = &model;
    // the settings as `settings` has them (an edited copy of the model's spec, say)
    const std::string study = single<StudySettings>(model, "<Study> element").name();
    const std::string sharing = single<LoadSharingSettings>(model, "<LoadSharing> element").name();
    const auto* studySpec = settings.findAs<StudySettingsSpec>(study);
    const auto* sharingSpec = settings.findAs<LoadSharingSettingsSpec>(sharing);
    if (!studySpec || !sharingSpec)
        throw std::invalid_argument("HybridStudy: the settings have no Study '" + study +
                                    "' or no LoadSharing '" + sharing + "'");
    p.settings = *studySpec;
    p.sharing = *sharingSpec;
    // the settings may be a sweep's edit of the model's: checked as the model's were
    Diagnostics checks;
    StudySettings(*studySpec).validate(checks);
    LoadSharingSettings(*sharingSpec).validate(checks);
    checks.throwIfErrors();
    p.controller = &single<Controller>(model, "controller");
    checkControllerSamples(*p.settings, *p.controller);
    p.motor = model.findComponentAs<Motor>(p.controller->fields().motor);
    p.cell = model.findComponentAs<LoadCell>(p.controller->fields().load_cell);
    p.muscles = model.componentsOf<HillMuscle>();
    const auto prescribed = model.componentsOf<PrescribedCoordinate>();
    if (prescribed.empty())
        throw InputError(SourceLocation{model.spec().sourceFile, 0}, "", "",
                         "a study needs at least one <PrescribedCoordinate>");
    p.driven = prescribed.front()->spec().coordinate;
    std::vector<std::string> prescribedNames;
    for (const auto* c : prescribed) prescribedNames.push_back(c->spec().coordinate);

    const SystemBuilder& built = model.built();
    const SimTK::State& s = model.initialState();
    p.coordinates = p.sharing->coordinateList();
    for (const auto& name : p.coordinates) {
        if (!built.hasCoordinate(name) || std::find(prescribedNames.begin(), prescribedNames.end(),
                                                    name) == prescribedNames.end())
            throw InputError(
                SourceLocation{model.spec().sourceFile, 0}, "LoadSharing", "",
                "coordinate '" + name + "' is not a prescribed coordinate of the model");
        p.coordinateU.push_back(built.uIndex(s, name));
    }
    for (const HillMuscle* m : p.muscles) {
        const MusclePath path = m->bindPath(model);
        bool free = false;
        for (const auto& c : path.getCoordinateNames())
            free = free || std::find(prescribedNames.begin(), prescribedNames.end(), c) ==
                               prescribedNames.end();
        p.lagged.push_back(free);
        PathGeometry g;
        path.calcGeometry(s, g, false);
        const int k = path.findCoordinate(p.driven);
        p.flexor.push_back(k >= 0 && g.momentArms[k] > 0);
    }
}

HybridStudy::~HybridStudy() = default;

StudyRun HybridStudy::run(const SimTK::State& initial,
                          const std::function<void(double)>& progress) const {
    const Parts& p = *m_parts;
    const Model& model = *p.model;
    const SystemBuilder& built = model.built();
    const auto wallStart = std::chrono::steady_clock::now();

    // resolve everything once
    const Motor::Handle motor = p.motor->bind(model);
    const LoadCell::Handle cell = p.cell->bind(model);
    const Controller::Handle controller = p.controller->bind(model);
    std::vector<MusclePath> paths;
    std::vector<AppliedTension> tensions;
    for (const HillMuscle* m : p.muscles) {
        paths.push_back(m->bindPath(model));
        tensions.push_back(m->bindTension(model));
    }
    const int nm = int(p.muscles.size()), nc = int(p.coordinates.size());
    // column of each load-sharing coordinate in each path's moment arms (-1: not spanned)
    std::vector<std::vector<int>> spans(nm, std::vector<int>(nc, -1));
    for (int i = 0; i < nm; ++i)
        for (int k = 0; k < nc; ++k) spans[i][k] = paths[i].findCoordinate(p.coordinates[k]);
    const SimTK::QIndex drivenQ = built.qIndex(initial, p.driven);
    const SimTK::UIndex drivenU = built.uIndex(initial, p.driven);

    LoadSharingSolverOptions options;
    options.ipopt.tolerance = p.sharing->tolerance;
    options.ipopt.maxIterations = p.sharing->max_iterations;
    options.direct.maxIterations = p.sharing->max_iterations;
    const std::unique_ptr<LoadSharingSolver> solver =
        makeLoadSharingSolver(p.sharing->solver, options);
    LoadSharingProblem problem(Eigen::MatrixXd::Zero(nc, nm), Eigen::VectorXd::Zero(nm),
                               Eigen::VectorXd::Zero(nc));
    problem.setExponent(p.sharing->p);
    problem.setResidualWeight(p.sharing->w);
    problem.setMinActivation(p.sharing->a_min);
    problem.setIncludePassiveForces(p.sharing->include_passive);
    LoadSharingResult result;

    // the table's columns
    std::vector<std::string> columns = {"time",         "mcp_flexion",  "mcp_flexion_speed",
                                        "motor_angle",  "motor_speed",  "desired_motor_angle",
                                        "motor_torque", "ring_force_x", "ring_force_y",
                                        "ring_force_z"};
    columns[1] = p.driven;
    columns[2] = p.driven + "_speed";
    for (const char* axis : {"x", "y", "z"})
        columns.push_back(std::string("ring_deflection_") + axis);
    for (const auto& c : p.coordinates) columns.push_back("id_torque_" + c);
    for (const auto& c : p.coordinates) columns.push_back("residual_" + c);
    for (const auto* m : p.muscles) columns.push_back("activation_" + m->name());
    for (const auto* m : p.muscles) columns.push_back("force_" + m->name());
    for (const auto* m : p.muscles) columns.push_back("fmax_" + m->name());
    for (const auto* m : p.muscles)
        for (const auto& c : p.coordinates) columns.push_back("moment_arm_" + m->name() + "_" + c);
    columns.push_back("load_sharing_status");
    columns.push_back("load_sharing_iterations");
    Table table(columns);
    const StudySettingsSpec& settings = *p.settings;
    const int frames = int(StudySettings::frameCount(settings));  // at most max_frames
    table.reserve(frames);

    std::unique_ptr<SimTK::Integrator> integrator = makeStudyIntegrator(model.system(), settings);
    // the time stepper handles the events (a sampled controller's loop) between frames
    SimTK::TimeStepper stepper(model.system(), *integrator);
    // control comes back to the watchdog at every event and internal step limit
    stepper.setReportAllSignificantStates(true);
    RunWatchdog watchdog(watchdogLimits(settings));
    SimTK::State start = initial;
    model.system().prescribe(start);
    stepper.initialize(start);

    SimTK::Vector motionForces;
    std::vector<PathGeometry> geometry(nm);
    std::vector<double> row(columns.size());
    Eigen::MatrixXd R(nc, nm);
    Eigen::VectorXd fmax(nm), passive(nm), tau(nc);
    int failures = 0;
    auto lastReport = std::chrono::steady_clock::now();
    // where the time goes: integration, inverse dynamics, muscles + load sharing, recording
    using Clock = std::chrono::steady_clock;
    double integrationTime = 0, inverseTime = 0, sharingTime = 0, recordTime = 0;
    auto lap = [](Clock::time_point& since) {
        const Clock::time_point now = Clock::now();
        const double seconds = std::chrono::duration<double>(now - since).count();
        since = now;
        return seconds;
    };
    for (int frame = 0; frame < frames; ++frame) {
        const double t = frameTime(frame, settings.report_interval);
        Clock::time_point clock = Clock::now();
        if (frame > 0 && !advanceWatched(stepper, *integrator, t, watchdog)) break;
        integrationTime += lap(clock);
        const SimTK::State& s = integrator->getState();
        if (std::abs(s.getTime() - t) > 1e-9 * std::max(1.0, t))
            throw std::runtime_error(
                "the integrator stopped at t = " + std::to_string(s.getTime()) +
                " s instead of the frame at " + std::to_string(t) + " s");
        model.system().realize(s, SimTK::Stage::Acceleration);
        model.matter().findMotionForces(s, motionForces);
        inverseTime += lap(clock);

        // muscles at this state
        for (int i = 0; i < nm; ++i) {
            paths[i].calcGeometry(s, geometry[i], true);
            // the force-velocity extrapolation can dip below zero at extreme shortening speeds
            fmax[i] = std::max(0.0, p.muscles[i]->calcMaxActiveForce(geometry[i].length,
                                                                     geometry[i].lengtheningSpeed));
            const FiberState fiber =
                p.muscles[i]->calcFiberState(geometry[i].length, geometry[i].lengtheningSpeed);
            passive[i] = p.muscles[i]->calcPassiveForce(fiber);
            for (int k = 0; k < nc; ++k)
                R(k, i) = spans[i][k] >= 0 ? geometry[i].momentArms[spans[i][k]] : 0.0;
        }
        for (int k = 0; k < nc; ++k) {
            // Simbody reports the motion's forces with the sign of constraint multipliers: the
            // torque the joint must supply is their negative (checked on a pendulum's closed form)
            tau[k] = -motionForces[p.coordinateU[k]];
            // what held muscle tensions already contribute, the muscles must still provide
            for (int i = 0; i < nm; ++i)
                if (p.lagged[i]) tau[k] += R(k, i) * tensions[i].get(s);
        }
        problem.setMomentArms(R);
        problem.setMaxForces(fmax);
        problem.setPassiveForces(passive);
        problem.setTorques(tau);
        solver->solve(problem, result);
        if (!result.isSolved()) ++failures;
        sharingTime += lap(clock);

        // the row
        const MotorTorques torques = motor.calcTorques(s);
        const ControllerReport report = controller.calcReport(s);
        const Vec3 f = cell.calcForce(s);
        std::size_t c = 0;
        row[c++] = s.getTime();
        row[c++] = s.getQ()[drivenQ];
        row[c++] = s.getU()[drivenU];
        row[c++] = torques.angle;
        row[c++] = torques.speed;
        row[c++] = report.desiredAngle;
        row[c++] = torques.applied;
        for (int i = 0; i < 3; ++i) row[c++] = f[i];
        const Vec3 d = cell.calcDeflection(s);
        for (int i = 0; i < 3; ++i) row[c++] = d[i];
        for (int k = 0; k < nc; ++k) row[c++] = tau[k];
        const bool have = result.hasActivations(nm);
        for (int k = 0; k < nc; ++k) row[c++] = have ? result.residual[k] : NAN;
        for (int i = 0; i < nm; ++i) row[c++] = have ? result.activations[i] : NAN;
        for (int i = 0; i < nm; ++i) row[c++] = have ? result.forces[i] : NAN;
        for (int i = 0; i < nm; ++i) row[c++] = fmax[i];
        for (int i = 0; i < nm; ++i)
            for (int k = 0; k < nc; ++k) row[c++] = R(k, i);
        row[c++] = statusCode(result.status);
        row[c++] = result.iterations;
        table.appendRow(row);
        if (!watchFrame(watchdog, built, s, d, f)) break;

        // the muscles that pull on free bodies ramp to their solved force over the next interval:
        // continuous in time, so the integrator goes on without a restart (the frame's state is
        // the integrator's own, as interpolation is off)
        for (int i = 0; i < nm; ++i)
            if (p.lagged[i] && have)
                tensions[i].rampTo(integrator->updAdvancedState(), result.forces[i],
                                   settings.report_interval);
        recordTime += lap(clock);

        if (progress) {
            const auto now = std::chrono::steady_clock::now();
            if (now - lastReport > std::chrono::milliseconds(50) || frame + 1 == frames) {
                progress(double(frame + 1) / frames);
                lastReport = now;
            }
        }
    }

    StudyRun run;
    run.table = std::move(table);
    StudySummaryInputs inputs;
    inputs.flexor = p.flexor;
    for (const auto* m : p.muscles) inputs.muscles.push_back(m->name());
    inputs.failures = failures;
    inputs.drivenSpeedColumn = p.driven + "_speed";
    inputs.oscillationWindow = settings.oscillation_window;
    inputs.oscillationThreshold = settings.oscillation_threshold;
    inputs.wallTime =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();
    run.summary = summarizeRun(run.table, inputs);
    addVerdict(watchdog, run.table, run.summary);
    run.summary["timing"] = {{"integration_s", integrationTime},
                             {"inverse_dynamics_s", inverseTime},
                             {"muscles_and_load_sharing_s", sharingTime},
                             {"recording_s", recordTime},
                             {"integrator_steps", integrator->getNumStepsTaken()},
                             {"realizations", integrator->getNumRealizations()}};
    // the parameters this run used, as the State holds them
    nlohmann::json& parameters = run.summary["parameters"];
    parameters["controller"] = p.controller->typeName();
    for (const auto& name : p.controller->law().parameterNames())
        parameters[name] = controller.getParameter(initial, name);
    parameters["sample_rate"] = p.controller->fields().sample_rate;
    parameters["motor_damping"] = motor.getDamping(initial);
    parameters["motor_coulomb_friction"] = motor.getCoulombFriction(initial);
    parameters["p"] = p.sharing->p;
    parameters["w"] = p.sharing->w;
    parameters["solver"] = p.sharing->solver;
    parameters["integrator"] = settings.integrator;
    parameters["accuracy"] = settings.accuracy;
    parameters["duration"] = settings.duration;
    return run;
}

}  // namespace handexo
