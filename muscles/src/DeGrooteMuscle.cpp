#include "handexo/muscles/DeGrooteMuscle.h"

#include <algorithm>
#include <nlohmann/json.hpp>

#include "handexo/muscles/DeGrooteCurves.h"

namespace handexo {

namespace {
FiberGeometry geometryOf(const DeGrooteMuscleSpec& s) {
    return {s.optimal_fiber_length, s.tendon_slack_length, s.pennation_angle,
            s.max_contraction_velocity};
}
}  // namespace

std::shared_ptr<const AttributeTable> DeGrooteMuscle::attributes() {
    using S = DeGrooteMuscleSpec;
    auto t = AttributeTable::forRecord<S>();
    addHillParameters<S>(*t);
    t->text<S>("tendon", &S::tendon)
        .choices({S::kRigid})
        .doc("rigid: l_T = l_ts (a compliant tendon is not implemented for this model)");
    t->real<S>("max_contraction_velocity", &S::max_contraction_velocity)
        .unit("1/s")
        .bounds(Bounds::positive())
        .doc("maximum shortening speed in optimal fibre lengths per second");
    t->real<S>("passive_fiber_strain_at_one_norm_force", &S::passive_fiber_strain_at_one_norm_force)
        .bounds(Bounds::positive())
        .doc("fibre strain at which the passive force is F0 (De Groote e0)");
    t->real<S>("tendon_strain_at_one_norm_force", &S::tendon_strain_at_one_norm_force)
        .bounds(Bounds::positive())
        .doc("tendon strain at which the tendon force is F0 (sets kT)");
    addPathPoints<S>(*t);
    return t;
}

FiberState DeGrooteMuscle::calcFiberState(double pathLength, double lengtheningSpeed) const {
    return calcRigidTendonFiberState(geometryOf(spec()), pathLength, lengtheningSpeed);
}

double DeGrooteMuscle::calcMaxActiveForce(double pathLength, double lengtheningSpeed) const {
    const FiberState f = calcFiberState(pathLength, lengtheningSpeed);
    const double force = spec().max_isometric_force *
                         degroote::calcActiveForceLength(f.normalizedFiberLength) *
                         degroote::calcForceVelocity(f.normalizedFiberVelocity) * f.cosPennation;
    return std::max(0.0, force);
}

double DeGrooteMuscle::calcPassiveForce(double pathLength, double lengtheningSpeed) const {
    const FiberState f = calcFiberState(pathLength, lengtheningSpeed);
    return spec().max_isometric_force *
           degroote::calcPassiveForceLength(f.normalizedFiberLength,
                                            spec().passive_fiber_strain_at_one_norm_force) *
           f.cosPennation;
}

double DeGrooteMuscle::calcTension(double pathLength, double lengtheningSpeed,
                                   double activation) const {
    const FiberState f = calcFiberState(pathLength, lengtheningSpeed);
    const double l = f.normalizedFiberLength;
    const double active = activation * degroote::calcActiveForceLength(l) *
                          degroote::calcForceVelocity(f.normalizedFiberVelocity);
    const double passive =
        degroote::calcPassiveForceLength(l, spec().passive_fiber_strain_at_one_norm_force);
    return spec().max_isometric_force * (active + passive) * f.cosPennation;
}

std::shared_ptr<const OutputTable> DeGrooteMuscle::outputs() {
    using H = Handle;
    using S = SimTK::State;
    auto t = std::make_shared<OutputTable>();
    Muscle::addOutputs(*t);
    const auto velocity = OutputStage::Velocity;
    const auto fiber = [](const H& h, const S& s) {
        const PathGeometry g = h.calcGeometry(s);
        return static_cast<const DeGrooteMuscle&>(h.muscle())
            .calcFiberState(g.length, g.lengtheningSpeed);
    };
    t->add<DeGrooteMuscle>("fiber_length", "m", velocity, "fibre length l_M (rigid tendon)",
                           [fiber](const H& h, const S& s) { return fiber(h, s).fiberLength; });
    t->add<DeGrooteMuscle>(
        "normalized_fiber_length", "", velocity, "l_M / l_opt",
        [fiber](const H& h, const S& s) { return fiber(h, s).normalizedFiberLength; });
    return t;
}

void DeGrooteMuscle::describe(const Model& model, const SimTK::State& state,
                              nlohmann::json& out) const {
    const auto& s = spec();
    const MusclePath path = bindPath(model);
    PathGeometry g;
    path.calcGeometry(state, g, true);
    const FiberState f = calcFiberState(g.length, g.lengtheningSpeed);
    nlohmann::json arms = nlohmann::json::object();
    for (std::size_t i = 0; i < g.momentArms.size(); ++i)
        arms[path.getCoordinateNames()[i]] = g.momentArms[i];
    out["max_isometric_force"] = s.max_isometric_force;
    out["optimal_fiber_length"] = s.optimal_fiber_length;
    out["tendon_slack_length"] = s.tendon_slack_length;
    out["pennation_angle"] = s.pennation_angle;
    out["tendon"] = s.tendon;
    out["path_length"] = g.length;
    out["lengthening_speed"] = g.lengtheningSpeed;
    out["moment_arms"] = arms;
    out["fiber_length"] = f.fiberLength;
    out["fiber_velocity"] = f.fiberVelocity;
    out["normalized_fiber_length"] = f.normalizedFiberLength;
    out["fiber_pennation_angle"] = f.pennationAngle;
    out["slack"] = f.slack;
    out["max_force_current_state"] = calcMaxActiveForce(g.length, g.lengtheningSpeed);
    out["passive_force"] = calcPassiveForce(g.length, g.lengtheningSpeed);
}

}  // namespace handexo
