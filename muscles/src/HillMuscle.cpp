#include "handexo/muscles/HillMuscle.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "handexo/base/PhysicalLimits.h"
#include "handexo/core/Model.h"

namespace handexo {

namespace {

void addCurveAttributes(AttributeTable& t) {
    using S = HillMuscleSpec;
    const Bounds positive = Bounds::positiveUpTo(100);
    t.real<S>("fmax_tendon_strain", &S::fmax_tendon_strain)
        .bounds(Bounds::closed(1e-4, 1))
        .doc("tendon strain at the maximum isometric force (Thelen eps0)");
    t.real<S>("fmax_muscle_strain", &S::fmax_muscle_strain)
        .bounds(Bounds::closed(1e-3, 10))
        .doc("passive fibre strain at the maximum isometric force (Thelen eps0M)");
    t.real<S>("kshape_active", &S::kshape_active)
        .bounds(positive)
        .doc("width of the Gaussian active force-length curve (Thelen gamma)");
    t.real<S>("kshape_passive", &S::kshape_passive)
        .bounds(positive)
        .doc("exponential shape of the passive force-length curve (Thelen kPE)");
    t.real<S>("af", &S::af).bounds(positive).doc("force-velocity shape factor (Thelen Af)");
    t.real<S>("flen", &S::flen)
        .bounds({1, 100, false, true})
        .doc("eccentric force plateau as a multiple of F0 (Thelen Flen)");
    t.real<S>("max_contraction_velocity", &S::max_contraction_velocity)
        .unit("1/s")
        .bounds(Bounds::positiveUpTo(1e3))
        .doc("maximum shortening speed in optimal fibre lengths per second");
    t.real<S>("fv_linear_extrap_threshold", &S::fv_linear_extrap_threshold)
        .bounds({0, 1, false, true})
        .doc("force-velocity curve continues linearly above this fraction of flen");
}

}  // namespace

std::shared_ptr<const AttributeTable> HillMuscle::attributes() {
    using S = HillMuscleSpec;
    auto t = AttributeTable::forRecord<S>();
    addHillParameters<S>(*t);
    t->text<S>("tendon", &S::tendon)
        .choices({S::kRigid, S::kCompliant})
        .doc("rigid: l_T = l_ts; compliant: fibre length from static force equilibrium");
    addCurveAttributes(*t);
    addPathPoints<S>(*t);
    return t;
}

void HillMuscle::validate(Diagnostics& diagnostics) const {
    Muscle::validate(diagnostics);
    const auto& s = spec();
    if (!(s.fv_linear_extrap_threshold * s.flen > 1))
        error(diagnostics, "fv_linear_extrap_threshold * flen must be > 1 (got " +
                               std::to_string(s.fv_linear_extrap_threshold * s.flen) + ")");
}

double HillMuscle::calcMaxActiveForce(double pathLength, double lengtheningSpeed) const {
    // the force-velocity extension dips below 0 at extreme shortening speeds
    return std::max(0.0, handexo::calcMaxActiveForce(spec(), pathLength, lengtheningSpeed));
}

std::shared_ptr<const OutputTable> HillMuscle::outputs() {
    using H = Handle;
    using S = SimTK::State;
    auto t = std::make_shared<OutputTable>();
    Muscle::addOutputs(*t);
    const auto velocity = OutputStage::Velocity;
    // the fibre state of this muscle's own curves
    const auto fiber = [](const H& h, const S& s) {
        const PathGeometry g = h.calcGeometry(s);
        return static_cast<const HillMuscle&>(h.muscle())
            .calcFiberState(g.length, g.lengtheningSpeed);
    };
    t->add<HillMuscle>("fiber_length", "m", velocity,
                       "fibre length l_M (the muscle's tendon mode, relaxed)",
                       [fiber](const H& h, const S& s) { return fiber(h, s).fiberLength; });
    t->add<HillMuscle>(
        "normalized_fiber_length", "", velocity, "l_M / l_opt",
        [fiber](const H& h, const S& s) { return fiber(h, s).normalizedFiberLength; });
    return t;
}

void HillMuscle::describe(const Model& model, const SimTK::State& state,
                          nlohmann::json& out) const {
    const auto& s = spec();
    const MusclePath path = bindPath(model);
    PathGeometry g;
    path.calcGeometry(state, g, true);
    // a compliant tendon's fibre state is shown relaxed (activation 0)
    const double activation = 0;
    const FiberState f = calcFiberState(g.length, g.lengtheningSpeed, activation);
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
    out["tendon_length"] = f.tendonLength;
    out["fiber_state_activation"] = activation;
    out["slack"] = f.slack;
    out["max_force_current_state"] = calcMaxActiveForce(g.length, g.lengtheningSpeed);
    out["passive_force"] = calcPassiveForce(f);
}

}  // namespace handexo
