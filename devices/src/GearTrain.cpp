#include "handexo/devices/GearTrain.h"

#include <algorithm>
#include <nlohmann/json.hpp>

#include "FollowerWeights.h"
#include "LinearCoupling.h"
#include "handexo/base/PhysicalLimits.h"
#include "handexo/core/Gravity.h"
#include "handexo/core/Model.h"
#include "handexo/core/PinJoint.h"
#include "handexo/core/SystemBuilder.h"
#include "handexo/core/TwoAxisJoint.h"

namespace handexo {

std::shared_ptr<const AttributeTable> GearTrain::attributes() {
    auto mesh = AttributeTable::forRecord<GearMesh>();
    mesh->text("driver", &GearMesh::driver).required().doc("coordinate of the driving gear");
    mesh->text("driven", &GearMesh::driven).required().doc("coordinate of the driven gear");
    mesh->real("ratio", &GearMesh::ratio)
        .bounds(Bounds::within(limits::kRatio))
        .doc("q_driven / q_driver (-1: equal meshing gears)");
    auto t = AttributeTable::forRecord<GearTrainSpec>();
    t->text("device", &GearTrainSpec::device)
        .doc("device name for the summary key independent_dofs_<device>");
    t->text("form", &GearTrainSpec::form)
        .choices({"coupler", "linear", "reduced"})
        .doc(
            "coupler: Simbody's CoordinateCoupler; linear: the same equation as a direct "
            "Constraint::Custom (cheaper per realize); reduced: one mobility, the driven gears "
            "follow the driver (their inertia reflected onto it; exact on a ground-fixed carrier)");
    t->children("Mesh", &GearTrainSpec::meshes, mesh, "one pair of meshing gears");
    return t;
}

std::vector<std::string> GearTrain::coordinates() const {
    std::vector<std::string> names;
    auto addOnce = [&](const std::string& n) {
        if (std::find(names.begin(), names.end(), n) == names.end()) names.push_back(n);
    };
    for (const auto& m : spec().meshes) {
        addOnce(m.driver);
        addOnce(m.driven);
    }
    return names;
}

void GearTrain::validate(Diagnostics& diagnostics) const {
    if (spec().meshes.empty()) error(diagnostics, "needs at least one <Mesh>");
    if (spec().form == "reduced") {
        // each driven gear follows one driver
        std::map<std::string, int> driven;
        for (const auto& m : spec().meshes)
            if (++driven[m.driven] == 2)
                diagnostics.error(m.where, typeName(), name(),
                                  "form=\"reduced\": coordinate '" + m.driven +
                                      "' is driven by two meshes (a loop needs a constraint form)");
    }
    for (const auto& m : spec().meshes) {
        if (m.ratio == 0)
            diagnostics.error(m.where, typeName(), name(), "Mesh ratio must be non-zero");
        if (m.driver == m.driven)
            diagnostics.error(m.where, typeName(), name(),
                              "Mesh couples '" + m.driver + "' to itself");
    }
}

void GearTrain::connect(ConnectContext& context) {
    // every coordinate must belong to a pin or two-axis joint of the model
    m_joints.clear();
    for (const auto& m : spec().meshes) {
        for (const std::string* coordinate : {&m.driver, &m.driven}) {
            const Component* owner = context.findJointOfCoordinate(*coordinate);
            if (!owner) {
                context.diagnostics().error(
                    m.where, typeName(), name(),
                    "Mesh names coordinate '" + *coordinate + "', which no joint of the model has");
            } else if (std::find(m_joints.begin(), m_joints.end(), owner->name()) ==
                       m_joints.end()) {
                m_joints.push_back(owner->name());
            }
        }
    }
    if (spec().form != "reduced") return;
    m_drivenJoints.clear();
    for (const auto& m : spec().meshes) {
        const Component* owner = context.findJointOfCoordinate(m.driven);
        if (!owner) continue;  // reported above
        const auto* pin = dynamic_cast<const PinJoint*>(owner);
        if (!pin)
            context.diagnostics().error(m.where, typeName(), name(),
                                        "form=\"reduced\": driven coordinate '" + m.driven +
                                            "' must belong to a PinJoint, not " +
                                            owner->typeName() + " '" + owner->name() + "'");
        else
            m_drivenJoints[m.driven] = pin;
    }
    m_gravity.reset();
    for (const Component* c : context.components())
        if (const auto* g = dynamic_cast<const Gravity*>(c)) m_gravity = g->spec().acceleration;
}

void GearTrain::prepare(SystemBuilder& builder) const {
    if (spec().form != "reduced") return;
    for (const auto& m : spec().meshes) builder.declareGeared(m.driven, name());
}

void GearTrain::addToSystem(SystemBuilder& builder) const {
    if (spec().form == "reduced") return addReduced(builder);
    for (const auto& m : spec().meshes) {
        const CoordinateInfo& driver = builder.coordinate(m.driver);
        const CoordinateInfo& driven = builder.coordinate(m.driven);
        if (spec().form == "linear") {
            SimTK::Constraint::Custom coupling(new LinearCoupling(
                builder.matter(), builder.matter().getMobilizedBody(driver.body),
                driver.qInMobilizer, builder.matter().getMobilizedBody(driven.body),
                driven.qInMobilizer, m.ratio));
            builder.addConstraint(name(), coupling.getConstraintIndex());
            continue;
        }
        // f(q_driver, q_driven) = ratio * q_driver - q_driven = 0
        SimTK::Vector coefficients(3);
        coefficients[0] = m.ratio;
        coefficients[1] = -1;
        coefficients[2] = 0;
        SimTK::Array_<SimTK::MobilizedBodyIndex> bodies{driver.body, driven.body};
        SimTK::Array_<SimTK::MobilizerQIndex> qs{SimTK::MobilizerQIndex(driver.qInMobilizer),
                                                 SimTK::MobilizerQIndex(driven.qInMobilizer)};
        SimTK::Constraint::CoordinateCoupler coupler(
            builder.matter(), new SimTK::Function::Linear(coefficients), bodies, qs);
        builder.addConstraint(name(), coupler.getConstraintIndex());
    }
}

void GearTrain::addReduced(SystemBuilder& builder) const {
    SimTK::SimbodyMatterSubsystem& matter = builder.matter();
    // build the followers in an order where each one's driver exists (a chain of meshes)
    std::vector<const GearMesh*> pending;
    for (const auto& m : spec().meshes) pending.push_back(&m);
    std::vector<BodyFrame> followers;
    while (!pending.empty()) {
        auto ready = std::find_if(pending.begin(), pending.end(), [&](const GearMesh* m) {
            return builder.hasCoordinate(m->driver);
        });
        if (ready == pending.end())
            throw InputError((*pending.front()).where, typeName(), name(),
                             "form=\"reduced\": the meshes driving '" + pending.front()->driven +
                                 "' form a loop; a loop needs a constraint form");
        const GearMesh& m = **ready;
        pending.erase(ready);
        followers.push_back(
            m_drivenJoints.at(m.driven)->addAsGearFollower(builder, m.driver, m.ratio));
    }
    // exact only on a ground-fixed carrier and driver (the reflected inertia is constant then)
    std::map<SimTK::MobilizedBodyIndex, double> reflected;
    for (const BodyFrame& f : followers) {
        const SimTK::MobilizedBody& driver = matter.getMobilizedBody(f.gear().driver);
        if (!isFixedToGround(matter, f.carrier()) ||
            !isFixedToGround(matter, driver.getParentMobilizedBody().getMobilizedBodyIndex()))
            throw InputError(location(), typeName(), name(),
                             "form=\"reduced\" needs the gears' carrier and the driving gear's "
                             "parent fixed to ground by welds; use form=\"linear\" otherwise");
        if (!SimTK::MobilizedBody::Pin::isInstanceOf(driver))
            throw InputError(location(), typeName(), name(),
                             "form=\"reduced\": the independent gear must be on a PinJoint");
        reflected[f.gear().driver] += reflectedInertia(f.gear());
    }
    // the driven gears' inertia as a disc on the driver's axis (its transverse moments, J/2, act
    // only on the ground-fixed bearings)
    for (const auto& [index, J] : reflected) {
        SimTK::MobilizedBody& driver = matter.updMobilizedBody(index);
        const SimTK::MassProperties& mp = driver.getDefaultMassProperties();
        const SimTK::Rotation& R_BM = driver.getDefaultOutboardFrame().R();
        const SimTK::Inertia disc = SimTK::Inertia(J / 2, J / 2, J).reexpress(~R_BM);
        driver.setDefaultMassProperties(
            SimTK::MassProperties(mp.getMass(), mp.getMassCenter(), mp.calcInertia() + disc));
    }
    if (m_gravity) {
        auto* weights = new FollowerWeights(
            matter, followers, SimTK::Vec3((*m_gravity)[0], (*m_gravity)[1], (*m_gravity)[2]));
        SimTK::Force::Custom force(builder.forces(), weights);  // Simbody owns it
        builder.addForce(name(), force.getForceIndex(), weights);
    }
}

int GearTrain::calcIndependentDofs(const Model& model, const SimTK::State& state) const {
    const SystemBuilder& built = model.built();
    SimTK::Matrix G;
    model.matter().calcG(state, G);
    // the columns of G that belong to this train's coordinates
    std::vector<int> columns;
    for (const auto& name : coordinates())
        if (!built.coordinate(name).isFollower()) columns.push_back(built.uIndex(state, name));
    SimTK::Matrix sub(G.nrow(), int(columns.size()));
    for (int j = 0; j < int(columns.size()); ++j) sub(j) = G(columns[j]);
    if (sub.nrow() == 0) return int(columns.size());
    SimTK::FactorQTZ qtz(sub, 1e-10);
    return int(columns.size()) - qtz.getRank();
}

void GearTrain::describe(const Model& model, const SimTK::State& state, nlohmann::json& out) const {
    nlohmann::json meshes = nlohmann::json::array();
    for (const auto& m : spec().meshes)
        meshes.push_back({{"driver", m.driver}, {"driven", m.driven}, {"ratio", m.ratio}});
    out["meshes"] = meshes;
    out["form"] = spec().form;
    out["coordinates"] = coordinates();
    // a reduced train's followers: what each adds to the driver's moment of inertia
    const SystemBuilder& built = model.built();
    nlohmann::json followers = nlohmann::json::array();
    for (const auto& name : coordinates()) {
        const CoordinateInfo& c = built.coordinate(name);
        if (!c.isFollower()) continue;
        followers.push_back(
            {{"body", c.followerBody},
             {"coordinate", name},
             {"ratio", c.ratio},
             {"reflected_inertia", reflectedInertia(built.frame(c.followerBody).gear())}});
    }
    if (!followers.empty()) out["followers"] = followers;
    out["independent_dofs"] = calcIndependentDofs(model, state);
}

void GearTrain::summarize(const Model& model, const SimTK::State& state,
                          nlohmann::json& summary) const {
    summary["independent_dofs_" + spec().device] = calcIndependentDofs(model, state);
}

}  // namespace handexo
