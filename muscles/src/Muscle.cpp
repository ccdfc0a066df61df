#include "handexo/muscles/Muscle.h"

#include <algorithm>

#include "PathTensionForce.h"
#include "handexo/base/PhysicalLimits.h"
#include "handexo/core/Body.h"
#include "handexo/core/Model.h"

namespace handexo {

std::shared_ptr<const AttributeTable> Muscle::pathPointAttributes() {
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

void Muscle::validate(Diagnostics& diagnostics) const {
    const auto& points = pathPoints();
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
}

void Muscle::connect(ConnectContext& context) {
    // each dangling body is reported at its own <PathPoint> line
    std::vector<std::string> bodies{Body::kGround};
    for (const Component* c : context.components())
        if (c->kind() == ComponentKind::Body) bodies.push_back(c->name());
    const auto& points = pathPoints();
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

std::vector<std::string> Muscle::requiredBodies() const {
    std::vector<std::string> bodies;
    for (const auto& p : pathPoints())
        if (std::find(bodies.begin(), bodies.end(), p.body) == bodies.end())
            bodies.push_back(p.body);
    return bodies;
}

void Muscle::addToSystem(SystemBuilder& builder) const {
    MusclePath path = MusclePath::bind(builder, pathPoints());
    auto* impl = new detail::PathTensionImpl(builder.matter(), builder.forces(), std::move(path));
    SimTK::Force::Custom force(builder.forces(), impl);  // the force owns impl
    builder.addForce(name(), force.getForceIndex(), impl);
}

MusclePath Muscle::bindPath(const Model& model) const {
    return MusclePath::bind(model.built(), pathPoints());
}

AppliedTension Muscle::bindTension(const Model& model) const {
    const auto* force =
        dynamic_cast<const detail::PathTensionImpl*>(model.built().customForce(name()));
    if (!force)
        throw std::logic_error(typeName() + " '" + name() + "' has no tension force in this model");
    return AppliedTension(*force);
}

Muscle::Handle Muscle::bind(const Model& model) const {
    return Handle(*this, bindPath(model), bindTension(model));
}

PathGeometry Muscle::Handle::calcGeometry(const SimTK::State& state) const {
    PathGeometry g;
    m_path.calcGeometry(state, g, true);
    return g;
}

void Muscle::addOutputs(OutputTable& t) {
    using H = Handle;
    using S = SimTK::State;
    const auto position = OutputStage::Position, velocity = OutputStage::Velocity;
    t.add<Muscle>("length", "m", position, "musculotendon path length L_MT",
                  [](const H& h, const S& s) { return h.path().calcLength(s); });
    t.add<Muscle>("lengthening_speed", "m/s", velocity, "dL_MT/dt, lengthening positive",
                  [](const H& h, const S& s) { return h.path().calcLengtheningSpeed(s); });
    t.addFamily<Muscle>(
        "moment_arm_<coordinate>", "m", position,
        "moment arm -dL/dq about a spanned coordinate (> 0: tension turns it the positive way)",
        [](const Muscle& m, const Model& model) { return m.bindPath(model).getCoordinateNames(); },
        [](const H& h, int k, const S& s) {
            PathGeometry g;
            h.path().calcGeometry(s, g, false);
            return g.momentArms[k];
        });
    t.add<Muscle>("max_active_force", "N", velocity,
                  "maximum attainable active force along the tendon, rigid tendon (eq. 3 f_max)",
                  [](const H& h, const S& s) {
                      const PathGeometry g = h.calcGeometry(s);
                      return h.muscle().calcMaxActiveForce(g.length, g.lengtheningSpeed);
                  });
    t.add<Muscle>("passive_force", "N", velocity, "passive fibre force along the tendon",
                  [](const H& h, const S& s) {
                      const PathGeometry g = h.calcGeometry(s);
                      return h.muscle().calcPassiveForce(g.length, g.lengtheningSpeed);
                  });
    t.add<Muscle>("tension", "N", OutputStage::Time,
                  "the tension the muscle applies to the system now (set by a study)",
                  [](const H& h, const S& s) { return h.tension().get(s); });
}

}  // namespace handexo
