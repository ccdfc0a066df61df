// Example (b), a muscle model of one's own: a linear force generator f = a F0 on a via-point
// path, with no force-length, force-velocity or passive curve. Load sharing treats it like any
// Muscle: its maximum active force is F0 whatever the state.
//
//   <LinearMuscle name="extra_flexor" max_isometric_force="20">
//     <PathPoint body="..." location="x y z"/> ...
//   </LinearMuscle>

#include "Examples.h"
#include "handexo/base/Registry.h"
#include "handexo/muscles/Muscle.h"

namespace examples {

using namespace handexo;

/// What a `<LinearMuscle>` says: its force scale and its path.
struct LinearMuscleSpec : SpecOf<LinearMuscleSpec> {
    static constexpr const char* kTypeName = "LinearMuscle";
    double max_isometric_force = 0;          ///< F0, N
    std::vector<PathPointSpec> path_points;  ///< origin first, insertion last
};

/// f = a F0 along the path (N); the path and the applied tension are Muscle's.
class LinearMuscle : public MuscleOf<LinearMuscleSpec> {
public:
    using MuscleOf::MuscleOf;
    double calcMaxActiveForce(double, double) const override { return spec().max_isometric_force; }
    double calcPassiveForce(double, double) const override { return 0; }
    double calcTension(double, double, double activation) const override {
        return activation * spec().max_isometric_force;
    }

    static std::shared_ptr<const AttributeTable> attributes() {
        using S = LinearMuscleSpec;
        auto t = AttributeTable::forRecord<S>();
        t->real<S>("max_isometric_force", &S::max_isometric_force)
            .unit("N")
            .required()
            .bounds(Bounds::positive())
            .doc("force at full activation F0");
        addPathPoints<S>(*t);
        return t;
    }
    /// The outputs every muscle declares (length, moment arms, max_active_force, ...).
    static std::shared_ptr<const OutputTable> outputs() {
        auto t = std::make_shared<OutputTable>();
        Muscle::addOutputs(*t);
        return t;
    }
};

void registerLinearMuscle(Registry& registry) {
    registry.add<LinearMuscleSpec, LinearMuscle>(
        "linear force generator f = a F0 on a via-point path (example)", LinearMuscle::attributes(),
        LinearMuscle::outputs());
}

}  // namespace examples
