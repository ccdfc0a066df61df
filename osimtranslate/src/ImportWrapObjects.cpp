// OpenSim wrap objects as muscles' <WrapSphere>, <WrapCylinder>, <WrapEllipsoid>, <WrapTorus>.

#include "ImportContext.h"
#include "handexo/muscles/WrapObjectTypes.h"

namespace handexo::osimport {

namespace {

template <class S>
S& addWrap(ImportContext& context, const OsimWrapObject& w, const std::string& body) {
    S& s = context.add<S>(osimWrapTypeName(w.type), w.name, w.where, true);
    s.body = body;
    s.translation = w.translation;
    s.xyz_body_rotation = w.xyz_body_rotation;
    s.quadrant = w.quadrant;
    s.active = w.active;
    context.setWrapObjectName(w.name, s.name);
    return s;
}

void importWrapObject(ImportContext& context, const OsimWrapObject& w, const std::string& body) {
    switch (w.type) {
        case OsimWrapType::Sphere:
            addWrap<WrapSphereSpec>(context, w, body).radius = w.radius;
            break;
        case OsimWrapType::Cylinder: {
            auto& s = addWrap<WrapCylinderSpec>(context, w, body);
            s.radius = w.radius;
            s.length = w.length;
            break;
        }
        case OsimWrapType::Ellipsoid:
            addWrap<WrapEllipsoidSpec>(context, w, body).dimensions = w.dimensions;
            break;
        case OsimWrapType::Torus: {
            auto& s = addWrap<WrapTorusSpec>(context, w, body);
            s.inner_radius = w.inner_radius;
            s.outer_radius = w.outer_radius;
            break;
        }
    }
}

}  // namespace

void importWrapObjects(ImportContext& context) {
    for (const OsimWrapObject& w : context.model().ground.wrap_objects)
        importWrapObject(context, w, "ground");
    // bodies are added first and keep their names (OpenSim's are unique)
    for (const OsimBody& body : context.model().bodies)
        for (const OsimWrapObject& w : body.wrap_objects) importWrapObject(context, w, body.name);
}

}  // namespace handexo::osimport
