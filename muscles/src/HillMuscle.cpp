#include "handexo/muscles/HillMuscle.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "PathTensionForce.h"
#include "handexo/base/PhysicalLimits.h"
#include "handexo/core/Body.h"
#include "handexo/core/Model.h"

namespace handexo {

namespace {

std::shared_ptr<const AttributeTable> pathPointAttributes() {
    using P = PathPointSpec;
    auto t = AttributeTable::forRecord<P>();
    t->reference<P>("body", &P::body)
        .required()
        .refersTo("Body")
        .doc("body the point is fixed on (or ground)");
    t->vec3<P>("location", &P::location)
        .unit("m")
        .bounds(Bounds::within(limits::kLength))
        .required()
        .doc("point in the body frame");
    return t;
}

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
    t->real<S>("max_isometric_force", &S::max_isometric_force)
        .unit("N")
        .required()
        .bounds(Bounds::positiveUpTo(limits::kForce))
        .doc("maximum isometric force F0");
    t->real<S>("optimal_fiber_length", &S::optimal_fiber_length)
        .unit("m")
        .required()
        .bounds(Bounds::positiveUpTo(limits::kLength))
        .doc("fibre length l_opt at which the active force peaks");
    t->real<S>("tendon_slack_length", &S::tendon_slack_length)
        .unit("m")
        .required()
        .bounds(Bounds::positiveUpTo(limits::kLength))
        .doc("tendon length l_ts below which the tendon is slack");
    t->angle<S>("pennation_angle", &S::pennation_angle)
        .bounds({0, M_PI / 2, true, false})
        .doc("pennation angle at the optimal fibre length (fixed-width pennation)");
    t->text<S>("tendon", &S::tendon)
        .choices({S::kRigid, S::kCompliant})
        .doc("rigid: l_T = l_ts; compliant: fibre length from static force equilibrium");
    addCurveAttributes(*t);
    t->children<S, PathPointSpec>("PathPoint", &S::path_points, pathPointAttributes(),
                                  "a point of the path: origin first, insertion last");
    return t;
}

void HillMuscle::validate(Diagnostics& diagnostics) const {
    const auto& s = spec();
    const auto& points = s.path_points;
    if (points.size() < 2) {
        error(diagnostics,
              "needs at least 2 <PathPoint> children (got " + std::to_string(points.size()) + ")");
    }
    for (std::size_t k = 0; k + 1 < points.size(); ++k) {
        if (points[k].body == points[k + 1].body && points[k].location == points[k + 1].location)
            diagnostics.error(points[k + 1].where, typeName(), name(),
                              "PathPoint " + std::to_string(k + 2) + " repeats point " +
                                  std::to_string(k + 1) + " (a path segment of zero length)");
    }
    if (!(s.fv_linear_extrap_threshold * s.flen > 1))
        error(diagnostics, "fv_linear_extrap_threshold * flen must be > 1 (got " +
                               std::to_string(s.fv_linear_extrap_threshold * s.flen) + ")");
}

void HillMuscle::connect(ConnectContext& context) {
    // each dangling body is reported at its own <PathPoint> line
    std::vector<std::string> bodies{Body::kGround};
    for (const Component* c : context.components())
        if (c->kind() == ComponentKind::Body) bodies.push_back(c->name());
    const auto& points = spec().path_points;
    for (std::size_t k = 0; k < points.size(); ++k) {
        const std::string& body = points[k].body;
        if (std::find(bodies.begin(), bodies.end(), body) != bodies.end()) continue;
        std::string message =
            "PathPoint " + std::to_string(k + 1) + ": body '" + body + "' names no Body";
        if (const Component* other = context.find(body)) {
            message += " ('" + body + "' is a " + other->typeName() + ")";
        } else {
            const std::string guess = closestName(body, bodies);
            if (!guess.empty()) message += "; did you mean '" + guess + "'?";
        }
        context.diagnostics().error(points[k].where, typeName(), name(), message);
    }
}

std::vector<std::string> HillMuscle::requiredBodies() const {
    std::vector<std::string> bodies;
    for (const auto& p : spec().path_points)
        if (std::find(bodies.begin(), bodies.end(), p.body) == bodies.end())
            bodies.push_back(p.body);
    return bodies;
}

void HillMuscle::addToSystem(SystemBuilder& builder) const {
    MusclePath path = MusclePath::bind(builder, spec().path_points);
    auto* impl = new detail::PathTensionImpl(builder.matter(), builder.forces(), std::move(path));
    SimTK::Force::Custom force(builder.forces(), impl);  // the force owns impl
    builder.addForce(name(), force.getForceIndex(), impl);
}

HillMuscle::Handle HillMuscle::bind(const Model& model) const {
    return Handle(*this, bindPath(model), bindTension(model));
}

PathGeometry HillMuscle::Handle::calcGeometry(const SimTK::State& state) const {
    PathGeometry g;
    m_path.calcGeometry(state, g, true);
    return g;
}

std::shared_ptr<const OutputTable> HillMuscle::outputs() {
    using H = Handle;
    using S = SimTK::State;
    auto t = std::make_shared<OutputTable>();
    const auto position = OutputStage::Position, velocity = OutputStage::Velocity;
    t->add<HillMuscle>("length", "m", position, "musculotendon path length L_MT",
                       [](const H& h, const S& s) { return h.path().calcLength(s); });
    t->add<HillMuscle>("lengthening_speed", "m/s", velocity, "dL_MT/dt, lengthening positive",
                       [](const H& h, const S& s) { return h.path().calcLengtheningSpeed(s); });
    t->addFamily<HillMuscle>(
        "moment_arm_<coordinate>", "m", position,
        "moment arm -dL/dq about a spanned coordinate (> 0: tension turns it the positive way)",
        [](const HillMuscle& m, const Model& model) {
            return m.bindPath(model).getCoordinateNames();
        },
        [](const H& h, int k, const S& s) {
            PathGeometry g;
            h.path().calcGeometry(s, g, false);
            return g.momentArms[k];
        });
    t->add<HillMuscle>("max_active_force", "N", velocity,
                       "maximum attainable force F0 fL fV cos(alpha), rigid tendon (eq. 3 f_max)",
                       [](const H& h, const S& s) {
                           const PathGeometry g = h.calcGeometry(s);
                           return h.muscle().calcMaxActiveForce(g.length, g.lengtheningSpeed);
                       });
    t->add<HillMuscle>("passive_force", "N", velocity, "passive fibre force along the tendon",
                       [](const H& h, const S& s) {
                           const PathGeometry g = h.calcGeometry(s);
                           return h.muscle().calcPassiveForce(
                               h.muscle().calcFiberState(g.length, g.lengtheningSpeed));
                       });
    t->add<HillMuscle>("tension", "N", OutputStage::Time,
                       "the tension the muscle applies to the system now (set by a study)",
                       [](const H& h, const S& s) { return h.tension().get(s); });
    t->add<HillMuscle>(
        "fiber_length", "m", velocity, "fibre length l_M (the muscle's tendon mode, relaxed)",
        [](const H& h, const S& s) {
            const PathGeometry g = h.calcGeometry(s);
            return h.muscle().calcFiberState(g.length, g.lengtheningSpeed).fiberLength;
        });
    t->add<HillMuscle>(
        "normalized_fiber_length", "", velocity, "l_M / l_opt", [](const H& h, const S& s) {
            const PathGeometry g = h.calcGeometry(s);
            return h.muscle().calcFiberState(g.length, g.lengtheningSpeed).normalizedFiberLength;
        });
    return t;
}

MusclePath HillMuscle::bindPath(const Model& model) const {
    return MusclePath::bind(model.built(), spec().path_points);
}

AppliedTension HillMuscle::bindTension(const Model& model) const {
    const auto* force =
        dynamic_cast<const detail::PathTensionImpl*>(model.built().customForce(name()));
    if (!force)
        throw std::logic_error("HillMuscle '" + name() + "' has no tension force in this model");
    return AppliedTension(*force);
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
