// Example (a), a control law of one's own that reads a model output the built-in laws do not:
// an impedance law about the finger's own joint angle,
//   tau = k (s q_finger - theta) - b theta_dot,
// with q_finger a coordinate's value read through the declared output `COORDINATE.value`
// (resolved once by name; Controller::outputsRead) and s the finger-to-motor scale.
//
//   <ImpedanceController name="controller" motor="motor" load_cell="load_cell"
//                        ring_gear="index_gear_angle" gear_ratio="-1"
//                        finger_coordinate="mcp_flexion" k="0.05" b="0.002"/>

#include "Examples.h"
#include "handexo/base/Registry.h"
#include "handexo/controllers/Controller.h"

namespace examples {

using namespace handexo;

/// The law: parameters k (N*m/rad), b (N*m*s/rad), finger_scale (-); ControlInputs::outputs[0]
/// is the finger coordinate's value (rad).
class ImpedanceLaw : public ControlLaw {
public:
    std::vector<std::string> parameterNames() const override { return {"k", "b", "finger_scale"}; }
    bool readsForce() const override { return false; }
    ControlOutputs calcOutputs(const ControlInputs& in, const RingKinematics&, const double* p,
                               const double*) const override {
        const double target = p[2] * in.outputs[0];
        return {p[0] * (target - in.motorAngle) - p[1] * in.motorSpeed, target};
    }
};

struct ImpedanceControllerSpec : SpecOf<ImpedanceControllerSpec>, ControllerFields {
    static constexpr const char* kTypeName = "ImpedanceController";
    std::string finger_coordinate = "mcp_flexion";  ///< the coordinate whose angle it follows
    double k = 0.05;                                ///< N*m/rad
    double b = 0.002;                               ///< N*m*s/rad
    double finger_scale = 1;                        ///< motor angle per finger angle (-)
};

class ImpedanceController : public ControllerOf<ImpedanceControllerSpec, ImpedanceLaw> {
public:
    using ControllerOf::ControllerOf;
    std::vector<std::string> outputsRead() const override {
        return {spec().finger_coordinate + ".value"};
    }

    static std::shared_ptr<const AttributeTable> attributes() {
        using S = ImpedanceControllerSpec;
        auto t = AttributeTable::forRecord<S>();
        addControllerAttributes<S>(*t);
        t->text<S>("finger_coordinate", &S::finger_coordinate)
            .doc("coordinate whose angle the motor follows");
        // the law's parameters live in the State: a sweep changes them without a rebuild
        t->real<S>("k", &S::k)
            .unit("N*m/rad")
            .bounds(Bounds::nonNegative())
            .inState()
            .doc("stiffness towards the finger's angle");
        t->real<S>("b", &S::b)
            .unit("N*m*s/rad")
            .bounds(Bounds::nonNegative())
            .inState()
            .doc("damping of the motor's speed");
        t->real<S>("finger_scale", &S::finger_scale).inState().doc("motor angle per finger angle");
        return t;
    }
};

void registerImpedanceController(Registry& registry) {
    registry.add<ImpedanceControllerSpec, ImpedanceController>(
        "impedance law about a finger coordinate's angle, read as a model output (example)",
        ImpedanceController::attributes(), ImpedanceController::outputs());
}

}  // namespace examples
