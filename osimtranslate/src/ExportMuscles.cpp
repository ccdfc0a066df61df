// handexo's Hill-type muscles as OpenSim's: <HillMuscle> as Thelen2003Muscle, <DeGrooteMuscle>
// as Millard2012EquilibriumMuscle (substituted); their paths' points and wraps.

#include "ExportContext.h"
#include "ExportFunctions.h"
#include "handexo/muscles/DeGrooteMuscle.h"
#include "handexo/muscles/HillMuscle.h"

namespace handexo::osimexport {

namespace {

OsimPathPointType typeOf(PathPointKind kind) {
    switch (kind) {
        case PathPointKind::Fixed:
            return OsimPathPointType::Fixed;
        case PathPointKind::Conditional:
            return OsimPathPointType::Conditional;
        case PathPointKind::Moving:
            return OsimPathPointType::Moving;
    }
    return OsimPathPointType::Fixed;
}

OsimPathPoint exportPoint(const std::string& muscle, std::size_t i, const PathPointSpec& p) {
    OsimPathPoint o;
    o.type = typeOf(p.kind);
    o.name = muscle + "-P" + std::to_string(i + 1);
    o.body = p.body;
    o.location = p.location;
    if (p.kind == PathPointKind::Conditional && p.range.size() == 2) {
        o.coordinate = p.coordinate;
        o.range = {p.range[0], p.range[1]};
    }
    if (p.kind == PathPointKind::Moving && p.functions.size() == 3) {
        o.x_coordinate = p.x_coordinate;
        o.y_coordinate = p.y_coordinate;
        o.z_coordinate = p.z_coordinate;
        o.x_location = {exportFunction(p.functions[0])};
        o.y_location = {exportFunction(p.functions[1])};
        o.z_location = {exportFunction(p.functions[2])};
    }
    return o;
}

OsimPath exportPath(const Muscle& m) {
    OsimPath path;
    for (std::size_t i = 0; i < m.pathPoints().size(); ++i)
        path.points.push_back(exportPoint(m.name(), i, m.pathPoints()[i]));
    for (std::size_t i = 0; i < m.pathWraps().size(); ++i) {
        const PathWrapSpec& w = m.pathWraps()[i];
        OsimPathWrap o;
        o.name = m.name() + "-W" + std::to_string(i + 1);
        o.wrap_object = w.wrap;
        o.method = w.method;
        if (w.range.size() == 2) o.range = {int(w.range[0]), int(w.range[1])};
        path.wraps.push_back(o);
    }
    return path;
}

template <class S>
OsimMuscle musclePart(const Muscle& m, const S& s, OsimMuscleType type) {
    OsimMuscle o;
    o.type = type;
    o.name = m.name();
    o.max_isometric_force = s.max_isometric_force;
    o.optimal_fiber_length = s.optimal_fiber_length;
    o.tendon_slack_length = s.tendon_slack_length;
    o.pennation_angle_at_optimal = s.pennation_angle;
    o.ignore_tendon_compliance = s.tendon == HillParameters::kRigid;
    o.max_contraction_velocity = s.max_contraction_velocity;
    o.path = exportPath(m);
    return o;
}

OsimMuscle exportHill(const HillMuscle& m) {
    const HillMuscleSpec& s = m.spec();
    OsimMuscle o = musclePart(m, s, OsimMuscleType::Thelen2003Muscle);
    OsimThelenParameters p;
    p.FmaxTendonStrain = s.fmax_tendon_strain;
    p.FmaxMuscleStrain = s.fmax_muscle_strain;
    p.KshapeActive = s.kshape_active;
    p.KshapePassive = s.kshape_passive;
    p.Af = s.af;
    p.Flen = s.flen;
    p.fv_linear_extrap_threshold = s.fv_linear_extrap_threshold;
    o.parameters = p;
    return o;
}

OsimMuscle exportDeGroote(const DeGrooteMuscle& m) {
    const DeGrooteMuscleSpec& s = m.spec();
    OsimMuscle o = musclePart(m, s, OsimMuscleType::Millard2012EquilibriumMuscle);
    OsimMillardParameters p;
    p.FiberForceLengthCurve.strain_at_one_norm_force = s.passive_fiber_strain_at_one_norm_force;
    p.TendonForceLengthCurve.strain_at_one_norm_force = s.tendon_strain_at_one_norm_force;
    o.parameters = p;
    return o;
}

}  // namespace

void exportMuscles(ExportContext& context) {
    for (const Muscle* m : context.model().componentsOf<Muscle>()) {
        if (const auto* h = dynamic_cast<const HillMuscle*>(m)) {
            context.osim().muscles.push_back(exportHill(*h));
        } else if (const auto* d = dynamic_cast<const DeGrooteMuscle*>(m)) {
            context.osim().muscles.push_back(exportDeGroote(*d));
            context.note(TranslationNoteKind::Substituted, *m,
                         "exported as Millard2012EquilibriumMuscle with its passive and tendon "
                         "strains at one normalised force and Millard's curve shapes "
                         "(docs/opensim.md)");
        } else {
            continue;  // a plugin's muscle model: left out with the other unmatched components
        }
        context.done(*m);
    }
}

}  // namespace handexo::osimexport
