// Gravity, couplers, coordinate limit forces (SI to OpenSim's degrees) and markers.

#include <cmath>

#include "ExportContext.h"
#include "ExportFunctions.h"
#include "handexo/core/CoordinateCouplerConstraint.h"
#include "handexo/core/CoordinateLimitForce.h"
#include "handexo/core/Gravity.h"
#include "handexo/core/Marker.h"

namespace handexo::osimexport {

namespace {

constexpr double kRadPerDeg = M_PI / 180;

void exportCoupler(ExportContext& context, const CoordinateCouplerConstraint& c) {
    OsimCoordinateCoupler o;
    o.name = c.name();
    o.independent_coordinate_names = {c.spec().independent_coordinate};
    o.dependent_coordinate_name = c.spec().dependent_coordinate;
    o.scale_factor = c.spec().scale_factor;
    o.isEnforced = c.spec().enforced;
    o.coupled_coordinates_function = exportFunction(c.spec().functions.at(0));
    context.osim().constraints.push_back(o);
}

// OpenSim takes a rotational coordinate's limits in degrees (ImportForces.cpp's inverse)
void exportLimitForce(ExportContext& context, const CoordinateLimitForce& f) {
    const auto& s = f.spec();
    const OsimCoordinate* q = context.osim().findCoordinate(s.coordinate);
    const double k = q && q->motion_type == OsimMotionType::Rotational ? kRadPerDeg : 1.0;
    OsimCoordinateLimitForce o;
    o.name = f.name();
    o.coordinate = s.coordinate;
    o.upper_limit = s.upper_limit / k;
    o.lower_limit = s.lower_limit / k;
    o.transition = s.transition / k;
    o.upper_stiffness = s.upper_stiffness * k;
    o.lower_stiffness = s.lower_stiffness * k;
    o.damping = s.damping * k;
    o.compute_dissipation_energy = s.compute_dissipation_energy;
    context.osim().coordinate_limit_forces.push_back(o);
}

}  // namespace

void exportForces(ExportContext& context) {
    for (const Gravity* g : context.model().componentsOf<Gravity>()) {
        context.osim().gravity = g->spec().acceleration;
        context.done(*g);
    }
    for (const auto* c : context.model().componentsOf<CoordinateCouplerConstraint>()) {
        exportCoupler(context, *c);
        context.done(*c);
    }
    for (const auto* f : context.model().componentsOf<CoordinateLimitForce>()) {
        exportLimitForce(context, *f);
        context.done(*f);
    }
    for (const Marker* m : context.model().componentsOf<Marker>()) {
        context.osim().markers.push_back(
            {m->name(), m->spec().body, m->spec().location, false, {}});
        context.done(*m);
    }
}

}  // namespace handexo::osimexport
