#include "handexo/studies/StudySettings.h"

namespace handexo {

std::shared_ptr<const AttributeTable> StudySettings::attributes() {
    using S = StudySettingsSpec;
    auto t = AttributeTable::forRecord<S>();
    t->real("duration", &S::duration).unit("s").bounds(Bounds::positive()).doc("simulated time");
    t->real("report_interval", &S::report_interval)
        .unit("s")
        .bounds(Bounds::positive())
        .doc("the frame interval: one load-sharing solve and (by default) one table row each");
    t->text("motion_coordinate", &S::motion_coordinate)
        .doc(
            "coordinate whose speed defines closing (>= 0) and opening, and which muscles are "
            "flexors (default: the first PrescribedCoordinate's)");
    t->text("integrator", &S::integrator)
        .choices({"cpodes", "rk_merson", "rk3", "rk_feldberg", "semi_explicit_euler2"})
        .doc("Simbody integrator (cpodes: implicit BDF, for the stiff ring springs)");
    t->real("accuracy", &S::accuracy)
        .bounds(Bounds::positive())
        .doc("relative accuracy of error-controlled integration");
    t->real("fixed_step", &S::fixed_step)
        .unit("s")
        .bounds(Bounds::nonNegative())
        .doc("fixed step size; 0 uses error control");
    t->real("oscillation_window", &S::oscillation_window)
        .unit("s")
        .bounds(Bounds::positive())
        .doc("moving-average window that separates motion from oscillation in the ring force");
    t->real("oscillation_threshold", &S::oscillation_threshold)
        .bounds(Bounds::positive())
        .doc("oscillation_index above which the run is reported as oscillating");
    return t;
}

void StudySettings::validate(Diagnostics& diagnostics) const {
    if (spec().report_interval > spec().duration)
        error(diagnostics, "report_interval must not exceed duration");
    if (spec().fixed_step > spec().report_interval)
        error(diagnostics, "fixed_step must not exceed report_interval");
}

}  // namespace handexo
