// The forces besides muscles: CoordinateLimitForce (OpenSim's units to SI); CoordinateActuator
// has no handexo element and is left out.

#include <cmath>

#include "ImportContext.h"
#include "handexo/core/CoordinateLimitForce.h"

namespace handexo::osimport {

namespace {

constexpr double kRadPerDeg = M_PI / 180;

void importLimitForce(ImportContext& context, const OsimCoordinateLimitForce& f) {
    const char* element = "CoordinateLimitForce";
    if (!f.appliesForce) {
        context.leftOut(f.where, element, f.name, "appliesForce is false: left out");
        return;
    }
    auto& s = context.add<CoordinateLimitForceSpec>(element, f.name, f.where);
    s.coordinate = f.coordinate;
    s.compute_dissipation_energy = f.compute_dissipation_energy;
    // OpenSim takes a rotational coordinate's limits in degrees and its stiffness and damping
    // per degree (OsimForce.h); handexo is SI throughout
    const OsimCoordinate* q = context.model().findCoordinate(f.coordinate);
    const double k = q && q->motion_type == OsimMotionType::Rotational ? kRadPerDeg : 1.0;
    s.upper_limit = f.upper_limit * k;
    s.lower_limit = f.lower_limit * k;
    s.transition = f.transition * k;
    s.upper_stiffness = f.upper_stiffness / k;
    s.lower_stiffness = f.lower_stiffness / k;
    s.damping = f.damping / k;
}

}  // namespace

void importForces(ImportContext& context) {
    for (const OsimCoordinateLimitForce& f : context.model().coordinate_limit_forces)
        importLimitForce(context, f);
    for (const OsimCoordinateActuator& a : context.model().coordinate_actuators)
        context.leftOut(a.where, "CoordinateActuator", a.name,
                        "no handexo element: a study's controller or prescribed motion drives "
                        "coordinates; left out");
}

}  // namespace handexo::osimport
