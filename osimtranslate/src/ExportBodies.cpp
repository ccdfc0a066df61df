// handexo bodies and wrap objects as OpenSim's: mass properties, mesh geometry, the wrap
// objects on each body.

#include "ExportContext.h"
#include "handexo/core/Body.h"
#include "handexo/muscles/WrapObjectTypes.h"

namespace handexo::osimexport {

namespace {

void exportGeometry(ExportContext& context, const Body& body, OsimBody& out) {
    for (const GeometrySpec& g : body.spec().geometry) {
        if (g.shape != "mesh") {
            context.note(TranslationNoteKind::DisplayOnly, body,
                         "a <Geometry shape=\"" + g.shape +
                             "\"> is left out (drawing only; "
                             "OpenSim's meshes are exported)");
            continue;
        }
        OsimMesh m;
        m.mesh_file = geometryFilePath(g);
        m.scale_factors = g.scale;
        out.meshes.push_back(m);
    }
}

OsimWrapObject wrapBase(const WrapObjectParameters& p, const std::string& name, OsimWrapType type) {
    OsimWrapObject w;
    w.type = type;
    w.name = name;
    w.translation = p.translation;
    w.xyz_body_rotation = p.xyz_body_rotation;
    w.active = p.active;
    w.quadrant = p.quadrant;
    return w;
}

OsimWrapObject exportWrapObject(const WrapObject& object) {
    const auto& p = object.parameters();
    if (const auto* s = dynamic_cast<const WrapSphereObject*>(&object)) {
        OsimWrapObject w = wrapBase(p, object.name(), OsimWrapType::Sphere);
        w.radius = s->spec().radius;
        return w;
    }
    if (const auto* c = dynamic_cast<const WrapCylinderObject*>(&object)) {
        OsimWrapObject w = wrapBase(p, object.name(), OsimWrapType::Cylinder);
        w.radius = c->spec().radius;
        w.length = c->spec().length;
        return w;
    }
    if (const auto* e = dynamic_cast<const WrapEllipsoidObject*>(&object)) {
        OsimWrapObject w = wrapBase(p, object.name(), OsimWrapType::Ellipsoid);
        w.dimensions = e->spec().dimensions;
        return w;
    }
    const auto& t = dynamic_cast<const WrapTorusObject&>(object);
    OsimWrapObject w = wrapBase(p, object.name(), OsimWrapType::Torus);
    w.inner_radius = t.spec().inner_radius;
    w.outer_radius = t.spec().outer_radius;
    return w;
}

}  // namespace

void exportBodies(ExportContext& context) {
    for (const Body* body : context.model().componentsOf<Body>()) {
        OsimBody b;
        b.name = body->name();
        b.mass = body->spec().mass;
        b.mass_center = body->spec().center_of_mass;
        b.inertia = body->spec().inertia;
        exportGeometry(context, *body, b);
        context.osim().bodies.push_back(b);
        context.done(*body);
    }
}

void exportWrapObjects(ExportContext& context) {
    for (const WrapObject* object : context.model().componentsOf<WrapObject>()) {
        OsimBody* b = context.body(object->parameters().body);
        if (!b) continue;  // the model's own check names the body
        b->wrap_objects.push_back(exportWrapObject(*object));
        context.done(*object);
    }
}

}  // namespace handexo::osimexport
