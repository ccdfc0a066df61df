// OpenSim muscles as handexo's Hill-type muscles: Thelen2003Muscle as <HillMuscle>; the
// deprecated Schutte1993 and Delp1990 as <HillMuscle> with Thelen's curves, and
// Millard2012Equilibrium as <DeGrooteMuscle>, each a substitution with a note (docs/opensim.md).

#include "ImportContext.h"
#include "ImportPaths.h"
#include "handexo/muscles/DeGrooteMuscleSpec.h"
#include "handexo/muscles/HillMuscleSpec.h"

namespace handexo::osimport {

namespace {

template <class S>
S& addMuscle(ImportContext& context, const OsimMuscle& m) {
    S& s = context.add<S>(osimMuscleTypeName(m.type), m.name, m.where);
    s.max_isometric_force = m.max_isometric_force;
    s.optimal_fiber_length = m.optimal_fiber_length;
    s.tendon_slack_length = m.tendon_slack_length;
    s.pennation_angle = m.pennation_angle_at_optimal;
    s.tendon = m.ignore_tendon_compliance ? HillParameters::kRigid : HillParameters::kCompliant;
    s.path_points = importPathPoints(m);
    s.path_wraps = importPathWraps(context, m);
    return s;
}

void importThelen(ImportContext& context, const OsimMuscle& m) {
    auto& s = addMuscle<HillMuscleSpec>(context, m);
    const auto& p = std::get<OsimThelenParameters>(m.parameters);
    s.fmax_tendon_strain = p.FmaxTendonStrain;
    s.fmax_muscle_strain = p.FmaxMuscleStrain;
    s.kshape_active = p.KshapeActive;
    s.kshape_passive = p.KshapePassive;
    s.af = p.Af;
    s.flen = p.Flen;
    s.fv_linear_extrap_threshold = p.fv_linear_extrap_threshold;
    s.max_contraction_velocity = m.max_contraction_velocity;
}

// Schutte's and Delp's SIMM splines become Thelen's curves with HillMuscle's defaults, the
// legacy set whose tendon reaches F0 at 3.3 % strain as the SIMM tendon curve does
void importSimmMuscle(ImportContext& context, const OsimMuscle& m) {
    auto& s = addMuscle<HillMuscleSpec>(context, m);
    // Schutte's and Delp's force-velocity does not use it: a file may leave it 0 (Lee et al.'s
    // <defaults>); Thelen's then takes HillMuscle's default
    if (m.max_contraction_velocity > 0) s.max_contraction_velocity = m.max_contraction_velocity;
    context.substituted(m.where, m.typeAsRead.empty() ? osimMuscleTypeName(m.type) : m.typeAsRead,
                        m.name,
                        "imported as <HillMuscle> (Thelen 2003 curves with HillMuscle's legacy "
                        "parameters); its tendon, active and passive force-length"
                        " and force-velocity splines, time_scale, activation1/2 and "
                        "damping or mass are not used (docs/opensim.md)");
}

void importMillard(ImportContext& context, const OsimMuscle& m) {
    auto& s = addMuscle<DeGrooteMuscleSpec>(context, m);
    const auto& p = std::get<OsimMillardParameters>(m.parameters);
    s.max_contraction_velocity = m.max_contraction_velocity;
    s.passive_fiber_strain_at_one_norm_force = p.FiberForceLengthCurve.strain_at_one_norm_force -
                                               p.FiberForceLengthCurve.strain_at_zero_force;
    s.tendon_strain_at_one_norm_force = p.TendonForceLengthCurve.strain_at_one_norm_force;
    context.substituted(m.where, osimMuscleTypeName(m.type), m.name,
                        "imported as <DeGrooteMuscle> (De Groote 2016's curves with Millard's "
                        "passive and tendon strains at one normalised force); the shapes of its "
                        "four curves and fiber_damping are not used (docs/opensim.md)");
}

void importMuscle(ImportContext& context, const OsimMuscle& m) {
    if (!m.appliesForce) {
        context.leftOut(m.where, osimMuscleTypeName(m.type), m.name,
                        "appliesForce is false: the muscle is left out");
        return;
    }
    switch (m.type) {
        case OsimMuscleType::Thelen2003Muscle:
            importThelen(context, m);
            break;
        case OsimMuscleType::Schutte1993Muscle_Deprecated:
        case OsimMuscleType::Delp1990Muscle_Deprecated:
            importSimmMuscle(context, m);
            break;
        case OsimMuscleType::Millard2012EquilibriumMuscle:
            importMillard(context, m);
            break;
    }
}

}  // namespace

void importMuscles(ImportContext& context) {
    for (const OsimMuscle& m : context.model().muscles) importMuscle(context, m);
    if (!context.model().muscles.empty())
        context.substituted(context.model().muscles.front().where, "Model", context.model().name,
                            "every muscle's activation dynamics (time constants, minimum and "
                            "default activation), min_control, max_control, optimal_force and "
                            "maximum_pennation_angle are not used: handexo's studies solve the "
                            "activations (docs/opensim.md)");
}

}  // namespace handexo::osimport
