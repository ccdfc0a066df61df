// OpenSim markers as <Marker>s (OpenSim's `fixed`, a flag for inverse kinematics, is not kept).

#include "ImportContext.h"
#include "handexo/core/Marker.h"

namespace handexo::osimport {

void importMarkers(ImportContext& context) {
    for (const OsimMarker& m : context.model().markers) {
        auto& s = context.add<MarkerSpec>("Marker", m.name, m.where);
        s.body = m.body;
        s.location = m.location;
    }
}

}  // namespace handexo::osimport
