#include "handexo/devices/GearTrain.h"

#include <algorithm>
#include <nlohmann/json.hpp>

#include "LinearCoupling.h"
#include "handexo/core/Model.h"
#include "handexo/core/PinJoint.h"
#include "handexo/core/SystemBuilder.h"
#include "handexo/core/TwoAxisJoint.h"

namespace handexo {

std::shared_ptr<const AttributeTable> GearTrain::attributes() {
    auto mesh = AttributeTable::forRecord<GearMesh>();
    mesh->text("driver", &GearMesh::driver).required().doc("coordinate of the driving gear");
    mesh->text("driven", &GearMesh::driven).required().doc("coordinate of the driven gear");
    mesh->real("ratio", &GearMesh::ratio).doc("q_driven / q_driver (-1: equal meshing gears)");
    auto t = AttributeTable::forRecord<GearTrainSpec>();
    t->text("device", &GearTrainSpec::device)
        .doc("device name for the summary key independent_dofs_<device>");
    t->text("form", &GearTrainSpec::form)
        .choices({"coupler", "linear"})
        .doc(
            "coupler: Simbody's CoordinateCoupler; linear: the same equation as a direct "
            "Constraint::Custom (cheaper per realize)");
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
}

void GearTrain::addToSystem(SystemBuilder& builder) const {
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

int GearTrain::calcIndependentDofs(const Model& model, const SimTK::State& state) const {
    const SystemBuilder& built = model.built();
    SimTK::Matrix G;
    model.matter().calcG(state, G);
    // the columns of G that belong to this train's coordinates
    std::vector<int> columns;
    for (const auto& name : coordinates()) columns.push_back(built.uIndex(state, name));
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
    out["coordinates"] = coordinates();
    out["independent_dofs"] = calcIndependentDofs(model, state);
}

void GearTrain::summarize(const Model& model, const SimTK::State& state,
                          nlohmann::json& summary) const {
    summary["independent_dofs_" + spec().device] = calcIndependentDofs(model, state);
}

}  // namespace handexo
