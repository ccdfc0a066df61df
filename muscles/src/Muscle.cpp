#include "handexo/muscles/Muscle.h"

#include <algorithm>

#include "PathElements.h"
#include "PathTensionForce.h"
#include "handexo/core/Model.h"
#include "handexo/muscles/WrapObject.h"

namespace handexo {

const std::vector<PathWrapSpec>& Muscle::pathWraps() const {
    static const std::vector<PathWrapSpec> none;
    return none;
}

std::shared_ptr<const AttributeTable> Muscle::pathPointAttributes(PathPointKind kind) {
    return detail::pathPointTable(kind);
}

std::shared_ptr<const AttributeTable> Muscle::pathWrapAttributes() {
    return detail::pathWrapTable();
}

void Muscle::validate(Diagnostics& diagnostics) const {
    detail::validatePath(*this, pathPoints(), pathWraps(), diagnostics);
}

void Muscle::connect(ConnectContext& context) {
    detail::PathReferences references =
        detail::connectPath(*this, pathPoints(), pathWraps(), context);
    m_wrapObjects = std::move(references.wrapObjects);
    m_pathJoints = std::move(references.joints);
}

std::vector<std::string> Muscle::requiredBodies() const {
    std::vector<std::string> bodies;
    auto need = [&](const std::string& body) {
        if (std::find(bodies.begin(), bodies.end(), body) == bodies.end()) bodies.push_back(body);
    };
    for (const auto& p : pathPoints()) need(p.body);
    for (const WrapObject* w : m_wrapObjects)
        if (w) need(w->parameters().body);
    return bodies;
}

void Muscle::addToSystem(SystemBuilder& builder) const {
    MusclePath path = MusclePath::bind(builder, pathPoints(), pathWraps(), m_wrapObjects);
    auto* impl = new detail::PathTensionImpl(builder.matter(), builder.forces(), std::move(path));
    SimTK::Force::Custom force(builder.forces(), impl);  // the force owns impl
    builder.addForce(name(), force.getForceIndex(), impl);
}

MusclePath Muscle::bindPath(const Model& model) const {
    return MusclePath::bind(model.built(), pathPoints(), pathWraps(), m_wrapObjects);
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
