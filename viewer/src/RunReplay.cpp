#include "handexo/viewer/RunReplay.h"

#include <Simbody.h>

#include <cmath>
#include <filesystem>

#include "DrawnPath.h"
#include "handexo/base/Diagnostics.h"
#include "handexo/base/XmlModel.h"
#include "handexo/core/Body.h"
#include "handexo/core/Model.h"
#include "handexo/core/SystemBuilder.h"
#include "handexo/devices/LoadCell.h"
#include "handexo/devices/RingBushing.h"
#include "handexo/muscles/Muscle.h"
#include "handexo/study/RunColumns.h"
#include "handexo/study/StateRecorder.h"

namespace handexo {

namespace {

constexpr double kDeg = 180 / M_PI;

std::vector<double> columnOr(const Table& t, const std::string& name) {
    return t.find(name) >= 0 ? t.column(name) : std::vector<double>{};
}

std::vector<double> inDegrees(std::vector<double> v) {
    for (double& x : v) x *= kDeg;
    return v;
}

}  // namespace

RunSource::RunSource(const std::string& path, const Registry& registry) : m_path(path) {
    namespace fs = std::filesystem;
    if (fs::is_directory(path)) {
        const std::string model = path + "/model.xml", states = path + "/states.csv",
                          series = path + "/timeseries.csv";
        for (const std::string& f : {model, states})
            if (!fs::exists(f))
                throw InputError(f +
                                 ": missing: this folder was not written by `handexo run` "
                                 "(or by a sweep with states); rerun the study to view it");
        m_model = std::make_unique<Model>(readModelFile(model, registry), registry);
        m_states = readTable(states);
        if (fs::exists(series)) m_timeseries = readTable(series);
        if (m_states.rowCount() == 0) throw InputError(states + ": no frames");
    } else if (fs::is_regular_file(path)) {
        m_model = std::make_unique<Model>(readModelFile(path, registry), registry);
    } else {
        throw InputError(path + ": no such run folder or model file");
    }
}

RunSource::~RunSource() = default;

ViewerModelInfo calcViewerModelInfo(const Model& model, const Table& timeseries) {
    ViewerModelInfo info;
    for (const Body* b : model.componentsOf<Body>()) info.bodies.push_back(b->name());
    // the driven coordinate is the timeseries' second column (HybridStudy)
    const std::string driven = timeseries.columnCount() > 1 ? timeseries.columns()[1] : "";
    for (const Muscle* m : model.componentsOf<Muscle>()) {
        ViewerModelInfo::Muscle muscle;
        muscle.name = m->name();
        muscle.points = detail::drawnPointCount(*m);
        muscle.maxIsometricForce = m->getMaxIsometricForce();
        // a flexor of the driven coordinate pulls it positive (as the study's summary groups it)
        const int arm = timeseries.find("moment_arm_" + m->name() + "_" + driven);
        if (arm >= 0 && timeseries.rowCount() > 0) {
            const double r = timeseries.at(0, arm);
            muscle.group = r > 0 ? "flexor" : r < 0 ? "extensor" : "";
        }
        info.muscles.push_back(muscle);
    }
    for (const RingBushing* r : model.componentsOf<RingBushing>())
        info.rings.push_back({r->name(), r->spec().ring_body, r->spec().finger_body});
    return info;
}

ViewerRun replayRun(const RunSource& source, const ViewerModelInfo& info,
                    const std::string& label) {
    const Model& model = source.model();
    const SystemBuilder& built = model.built();
    const SimTK::SimbodyMatterSubsystem& matter = model.matter();
    ViewerRun run;
    run.label = label;
    run.source = source.path();

    // resolve once
    std::vector<const BodyFrame*> bodies;
    for (const auto& name : info.bodies) bodies.push_back(&built.frame(name));
    std::vector<MusclePath> paths;
    std::vector<int> drawn;  // points drawn of each muscle in every frame
    for (const auto& m : info.muscles) {
        paths.push_back(model.findComponentAs<Muscle>(m.name)->bindPath(model));
        drawn.push_back(m.points);
    }
    std::vector<RingBushing::Handle> rings;
    for (const auto& r : info.rings)
        rings.push_back(model.findComponentAs<RingBushing>(r.name)->bind(model));

    SimTK::State state = model.initialState();
    const std::size_t frames = source.isRun() ? source.states().rowCount() : 1;
    const StateRecorder recorder(model);
    PathGeometry geometry;
    for (std::size_t k = 0; k < frames; ++k) {
        if (source.isRun()) recorder.apply(source.states(), k, state);
        model.system().realize(state, SimTK::Stage::Velocity);
        run.time.push_back(state.getTime());
        for (const BodyFrame* b : bodies) {
            const SimTK::Transform X_GB = b->calcPose(matter, state);
            const SimTK::Quaternion q = X_GB.R().convertRotationToQuaternion();  // (w, x, y, z)
            for (int i = 0; i < 3; ++i) run.bodyPoses.push_back(X_GB.p()[i]);
            for (int i : {1, 2, 3, 0}) run.bodyPoses.push_back(q[i]);
        }
        for (std::size_t i = 0; i < paths.size(); ++i) {
            paths[i].calcGeometry(state, geometry, false);
            detail::appendDrawnPoints(geometry, drawn[i], run.musclePoints);
        }
        for (const RingBushing::Handle& ring : rings) {
            const Vec3 c = ring.ringCentreInGround(state);
            const Vec3 f = ring.calcOutputs(state).forceInGround;
            run.ringCentres.insert(run.ringCentres.end(), c.begin(), c.end());
            run.ringForces.insert(run.ringForces.end(), f.begin(), f.end());
        }
    }

    // what the run recorded of the muscles and the devices
    const Table& series = source.timeseries();
    if (series.rowCount() == 0) return run;
    const std::vector<double>& t = requireColumn(series, run_columns::kTime, source.path());
    if (t.size() != frames)
        throw InputError(source.path() + ": timeseries.csv has " + std::to_string(t.size()) +
                         " frames and states.csv " + std::to_string(frames));
    for (std::size_t k = 0; k < frames; ++k)
        if (std::abs(t[k] - run.time[k]) > 1e-9)
            throw InputError(source.path() + ": frame " + std::to_string(k) +
                             " is at t = " + std::to_string(t[k]) + " s in timeseries.csv and " +
                             std::to_string(run.time[k]) + " s in states.csv");
    for (const auto& m : info.muscles) {
        run.activation.push_back(columnOr(series, run_columns::activation(m.name)));
        run.force.push_back(columnOr(series, run_columns::force(m.name)));
        std::vector<double> normalized = run.force.back();
        for (double& f : normalized) f /= m.maxIsometricForce;
        run.normalizedForce.push_back(normalized);
    }
    run.drivenCoordinate = series.columns()[1];
    run.drivenAngleDeg = inDegrees(series.column(1));
    run.motorAngleDeg = inDegrees(columnOr(series, run_columns::kMotorAngle));
    run.ringForceZ = columnOr(series, run_columns::kRingForceZ);
    return run;
}

}  // namespace handexo
