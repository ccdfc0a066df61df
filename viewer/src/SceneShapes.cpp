#include "handexo/viewer/SceneShapes.h"

#include <Simbody.h>

#include <Eigen/Eigenvalues>
#include <map>
#include <set>

#include "handexo/core/Body.h"
#include "handexo/core/Joint.h"
#include "handexo/core/Marker.h"
#include "handexo/core/Model.h"
#include "handexo/core/PinJoint.h"
#include "handexo/core/SystemBuilder.h"
#include "handexo/devices/GearTrain.h"
#include "handexo/devices/LoadCell.h"
#include "handexo/devices/RingBushing.h"

namespace handexo {

namespace {

constexpr double kTissueDensity = 1100;                    // kg/m^3
constexpr double kRingRadius = 0.009, kRingTube = 0.0015;  // m
const Vec3 kBoneColor{0.89, 0.85, 0.78}, kPartColor{0.30, 0.32, 0.36}, kGearColor{0.62, 0.64, 0.68},
    kRingColor{0.18, 0.19, 0.22}, kCellColor{0.80, 0.80, 0.82};

Vec3 toArray(const SimTK::Vec3& v) {
    return {v[0], v[1], v[2]};
}

std::array<double, 4> quaternionOf(const SimTK::Rotation& R) {
    const SimTK::Quaternion q = R.convertRotationToQuaternion();  // (w, x, y, z)
    return {q[1], q[2], q[3], q[0]};
}

// S with its z along `direction` (in B)
SimTK::Rotation zAlong(const SimTK::Vec3& direction) {
    return SimTK::Rotation(SimTK::UnitVec3(direction), SimTK::ZAxis);
}

SceneShape fromGeometry(const BodySpec& body, const GeometrySpec& g) {
    SceneShape s;
    s.body = body.name;
    s.shape = g.shape;
    s.origin = "Body '" + body.name + "'";
    SimTK::Rotation R_BS = bodyFixedXYZ(g.orientation);
    s.position = g.location;
    s.length = g.length;
    if ((g.shape == "capsule" || g.shape == "cylinder") && g.hasEnds()) {
        const SimTK::Vec3 from = toVec3(g.from), to = toVec3(g.to);
        s.position = toArray((from + to) / 2);
        s.length = (to - from).norm();
        R_BS = zAlong(to - from);
    }
    s.quaternion = quaternionOf(R_BS);
    s.radius = g.radius;
    s.tubeRadius = g.tube_radius;
    s.size = g.size;
    s.radii = g.radii;
    if (g.shape == "mesh") s.meshFile = geometryFilePath(g);
    s.scale = g.scale;
    s.color = g.color;
    s.opacity = g.opacity;
    return s;
}

// the frames of the joints: which joint has each body as its child, and the joints on each body
struct JointCentres {
    std::map<std::string, Vec3> own;                    // body -> its joint centre, in B
    std::map<std::string, std::vector<Vec3>> outboard;  // body -> child joint centres, in B
};

JointCentres findJointCentres(const Model& model) {
    JointCentres c;
    for (const auto& component : model.components())
        if (const auto* j = dynamic_cast<const JointFrames*>(&component->baseSpec())) {
            c.own[j->child] = j->location_in_child;
            c.outboard[j->parent].push_back(j->location_in_parent);
        }
    return c;
}

// the bodies that are parts of a device: a gear train's carriers and gears, the rings' bodies
std::set<std::string> findDeviceBodies(const Model& model) {
    std::set<std::string> bodies;
    for (const GearTrain* train : model.componentsOf<GearTrain>())
        for (const std::string& coordinate : train->coordinates()) {
            const std::string& joint = model.built().coordinate(coordinate).joint;
            if (const auto* j =
                    dynamic_cast<const JointFrames*>(&model.findComponent(joint)->baseSpec())) {
                bodies.insert(j->parent);
                bodies.insert(j->child);
            }
        }
    for (const RingBushing* ring : model.componentsOf<RingBushing>())
        bodies.insert(ring->spec().ring_body);
    return bodies;
}

// capsules from the body's joint centre to each other point on it, holding its mass
std::vector<SceneShape> boneCapsules(const BodySpec& body, const Vec3& centre,
                                     const std::vector<Vec3>& points) {
    const SimTK::Vec3 c = toVec3(centre);
    double total = 0;
    for (const Vec3& p : points) total += (toVec3(p) - c).norm();
    std::vector<SceneShape> shapes;
    if (total <= 0) return shapes;
    const double radius = std::sqrt(body.mass / (kTissueDensity * SimTK::Pi * total));
    for (const Vec3& p : points) {
        const SimTK::Vec3 d = toVec3(p) - c;
        if (d.norm() < 1e-9) continue;
        SceneShape s;
        s.body = body.name;
        s.shape = "capsule";
        s.origin = "default of Body '" + body.name + "'";
        s.position = toArray(c + d / 2);
        s.quaternion = quaternionOf(zAlong(d));
        s.length = d.norm();
        s.radius = radius;
        s.color = kBoneColor;
        shapes.push_back(s);
    }
    return shapes;
}

std::vector<SceneShape> defaultBodyShapes(const Model& model, const BodySpec& body,
                                          const JointCentres& joints,
                                          const std::set<std::string>& deviceBodies) {
    if (body.mass == 0) return {};
    SceneShape box = inertiaBox(body.mass, body.center_of_mass, body.inertia);
    box.body = body.name;
    box.origin = "default of Body '" + body.name + "'";
    box.color = deviceBodies.count(body.name) ? kPartColor : kBoneColor;
    const bool hasBox = box.size[0] > 0;
    if (deviceBodies.count(body.name))
        return hasBox ? std::vector<SceneShape>{box} : std::vector<SceneShape>{};
    // a bone: its own joint centre to the joint centres and markers on it
    const auto own = joints.own.find(body.name);
    const Vec3 centre = own != joints.own.end() ? own->second : Vec3{0, 0, 0};
    std::vector<Vec3> points;
    if (const auto it = joints.outboard.find(body.name); it != joints.outboard.end())
        points = it->second;
    for (const Marker* m : model.componentsOf<Marker>())
        if (m->spec().body == body.name) points.push_back(m->spec().location);
    std::vector<SceneShape> capsules = boneCapsules(body, centre, points);
    if (capsules.empty() && hasBox) capsules.push_back(box);
    return capsules;
}

// each gear a cylinder of its pitch radius on its pin's axis
void addGears(const Model& model, const GearTrain& train, std::vector<SceneShape>& out) {
    const SystemBuilder& built = model.built();
    const SimTK::State& state = model.initialState();
    struct Axis {
        const PinJointSpec* pin = nullptr;
        SimTK::Vec3 point, direction;  // in G
    };
    auto axisOf = [&](const std::string& coordinate) {
        Axis a;
        const Component* joint = model.findComponent(built.coordinate(coordinate).joint);
        const auto* pin = dynamic_cast<const PinJoint*>(joint);
        if (!pin) return a;
        a.pin = &pin->spec();
        const SimTK::Transform X_GB = built.frame(a.pin->child).calcPose(built.matter(), state);
        a.point = X_GB * toVec3(a.pin->location_in_child);
        a.direction = X_GB.R() * SimTK::Vec3(SimTK::UnitVec3(toVec3(a.pin->axis)));
        return a;
    };
    std::map<std::string, double> radius;  // coordinate -> pitch radius (first mesh that sets it)
    for (const GearMesh& mesh : train.spec().meshes) {
        const Axis driver = axisOf(mesh.driver), driven = axisOf(mesh.driven);
        if (!driver.pin || !driven.pin) continue;
        const SimTK::Vec3 r = driven.point - driver.point;
        const double d = (r - SimTK::dot(r, driver.direction) * driver.direction).norm();
        const double k = std::abs(mesh.ratio);
        radius.emplace(mesh.driver, d * k / (1 + k));
        radius.emplace(mesh.driven, d / (1 + k));
    }
    for (const std::string& coordinate : train.coordinates()) {
        const auto it = radius.find(coordinate);
        const Axis a = axisOf(coordinate);
        if (it == radius.end() || !a.pin || it->second <= 0) continue;
        SceneShape s;
        s.body = a.pin->child;
        s.shape = "cylinder";
        s.origin = "GearTrain '" + train.name() + "'";
        s.position = a.pin->location_in_child;
        s.quaternion = quaternionOf(zAlong(toVec3(a.pin->axis)));
        s.radius = it->second;
        s.length = 0.5 * it->second;
        s.color = kGearColor;
        out.push_back(s);
    }
}

// the largest radius of the capsules and cylinders drawn on `body`, or 0
double limbRadius(const std::vector<SceneShape>& shapes, const std::string& body) {
    double r = 0;
    for (const SceneShape& s : shapes)
        if (s.body == body && (s.shape == "capsule" || s.shape == "cylinder"))
            r = std::max(r, s.radius);
    return r;
}

// R_BF of a ring's frame on its ring body
SimTK::Rotation ringFrame(const RingBushingSpec& ring) {
    return bodyFixedXYZ(ring.ring_orientation);
}

double ringRadius(const std::vector<SceneShape>& shapes, const RingBushingSpec& ring) {
    const double limb = limbRadius(shapes, ring.finger_body);
    return limb > 0 ? limb + kRingTube : kRingRadius;
}

}  // namespace

SceneShape inertiaBox(double mass, const Vec3& centerOfMass, const Inertia6& I) {
    SceneShape s;
    s.shape = "box";
    s.position = centerOfMass;
    if (mass <= 0 || inertiaProblem(I) != "" || (I[0] == 0 && I[1] == 0 && I[2] == 0)) return s;
    Eigen::Matrix3d m;
    m << I[0], I[3], I[4], I[3], I[1], I[5], I[4], I[5], I[2];
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(m);
    Eigen::Matrix3d axes = eigen.eigenvectors();
    if (axes.determinant() < 0) axes.col(2) = -axes.col(2);
    const Eigen::Vector3d p = eigen.eigenvalues();
    for (int i = 0; i < 3; ++i) {
        const double sum = p[(i + 1) % 3] + p[(i + 2) % 3] - p[i];
        // a flat inertia (I1 + I2 = I3) gives a sheet: draw it 0.5 mm thick
        s.size[i] = std::max(5e-4, std::sqrt(std::max(0.0, 6 * sum / mass)));
    }
    SimTK::Mat33 R;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) R(r, c) = axes(r, c);
    s.quaternion = quaternionOf(SimTK::Rotation(R, true));
    return s;
}

std::vector<SceneShape> calcSceneShapes(const Model& model) {
    std::vector<SceneShape> shapes;
    const JointCentres joints = findJointCentres(model);
    const std::set<std::string> deviceBodies = findDeviceBodies(model);
    for (const Body* body : model.componentsOf<Body>()) {
        const BodySpec& spec = body->spec();
        if (!spec.geometry.empty()) {
            for (const GeometrySpec& g : spec.geometry) shapes.push_back(fromGeometry(spec, g));
        } else {
            for (SceneShape& s : defaultBodyShapes(model, spec, joints, deviceBodies))
                shapes.push_back(std::move(s));
        }
    }
    for (const GearTrain* train : model.componentsOf<GearTrain>()) addGears(model, *train, shapes);
    const std::vector<SceneShape> bodies = shapes;
    for (const RingBushing* ring : model.componentsOf<RingBushing>()) {
        const RingBushingSpec& r = ring->spec();
        SceneShape s;
        s.body = r.ring_body;
        s.shape = "torus";
        s.origin = "RingBushing '" + ring->name() + "'";
        s.position = r.ring_location;
        // the torus around F's x, the phalanx's direction: S's z along F's x
        s.quaternion = quaternionOf(ringFrame(r) * SimTK::Rotation(SimTK::Pi / 2, SimTK::YAxis));
        s.radius = ringRadius(bodies, r);
        s.tubeRadius = kRingTube;
        s.color = kRingColor;
        shapes.push_back(s);
    }
    for (const LoadCell* cell : model.componentsOf<LoadCell>()) {
        const auto* ring = model.findComponentAs<RingBushing>(cell->spec().bushing);
        if (!ring) continue;
        const RingBushingSpec& r = ring->spec();
        const SimTK::Rotation R_BC = ringFrame(r) * bodyFixedXYZ(cell->spec().orientation);
        const Vec3 size{0.016, 0.016, 0.008};
        const double offset = ringRadius(bodies, r) + kRingTube + size[2] / 2;
        SceneShape s;
        s.body = r.ring_body;
        s.shape = "box";
        s.origin = "LoadCell '" + cell->name() + "'";
        s.position = toArray(toVec3(r.ring_location) + R_BC * SimTK::Vec3(0, 0, -offset));
        s.quaternion = quaternionOf(R_BC);
        s.size = size;
        s.color = kCellColor;
        shapes.push_back(s);
    }
    return shapes;
}

}  // namespace handexo
