// OpenSim's CoordinateCouplerConstraint as handexo's: one independent coordinate only.

#include "ImportContext.h"
#include "ImportFunctions.h"
#include "handexo/core/CoordinateCouplerConstraint.h"

namespace handexo::osimport {

namespace {

void importCoupler(ImportContext& context, const OsimCoordinateCoupler& c) {
    const char* element = "CoordinateCouplerConstraint";
    if (c.independent_coordinate_names.size() != 1) {
        context.leftOut(c.where, element, c.name,
                        "couples " + std::to_string(c.independent_coordinate_names.size()) +
                            " independent coordinates; handexo's coupler takes one, so the "
                            "constraint is left out");
        return;
    }
    auto& s = context.add<CoordinateCouplerConstraintSpec>(element, c.name, c.where);
    s.independent_coordinate = c.independent_coordinate_names.front();
    s.dependent_coordinate = c.dependent_coordinate_name;
    s.scale_factor = c.scale_factor;
    s.enforced = c.isEnforced;
    s.functions.push_back(
        importFunction(c.coupled_coordinates_function, std::string(element) + " '" + c.name + "'"));
}

}  // namespace

void importConstraints(ImportContext& context) {
    for (const OsimCoordinateCoupler& c : context.model().constraints) importCoupler(context, c);
}

}  // namespace handexo::osimport
