#pragma once
/// \file
/// The exoskeleton's servo (Dynamixel XM430-W350) as a torque on the motor gear's coordinate.
///
/// \par Theory
/// tau = sat(u) - b * w - tau_c * tanh(w / w_c), where u is the commanded torque (a MotorCommand,
/// 0 when none is attached), sat() clips it to +-torque_limit (stall torque 4.1 N*m at 12 V),
/// w the gear speed (rad/s), b the viscous damping (N*m*s/rad) and tau_c a smooth Coulomb friction
/// (N*m) with transition speed w_c (rad/s). Damping and friction are what the passive
/// (unpowered-torque) mode feels; both are held in the State (Attribute::inState), so a sweep
/// changes them without rebuilding the system.

#include "handexo/base/Component.h"
#include "handexo/base/Output.h"

namespace SimTK {
class State;
}

namespace handexo {

class MotorCommand;
class MotorImpl;
class SystemBuilder;

struct MotorSpec : SpecOf<MotorSpec> {
    static constexpr const char* kTypeName = "Motor";
    std::string coordinate;                   ///< the motor gear's coordinate (rad)
    double torque_limit = 4.1;                ///< N*m, symmetric
    double damping = 0;                       ///< b, N*m*s/rad
    double coulomb_friction = 0;              ///< tau_c, N*m
    double friction_transition_speed = 0.05;  ///< w_c, rad/s
};

/// The parts of the motor torque at a State.
struct MotorTorques {
    double commanded = 0;  ///< u, N*m
    double applied = 0;    ///< sat(u), N*m
    double damping = 0;    ///< -b w, N*m
    double friction = 0;   ///< -tau_c tanh(w / w_c), N*m
    double total = 0;      ///< applied + damping + friction, N*m
    double angle = 0;      ///< rad
    double speed = 0;      ///< rad/s
};

class Motor : public ComponentOf<MotorSpec> {
public:
    using ComponentOf::ComponentOf;
    ComponentKind kind() const override { return ComponentKind::Force; }
    void connect(ConnectContext& context) override;
    std::vector<std::string> requiredComponents() const override { return {m_joint}; }
    void addToSystem(SystemBuilder& builder) const override;
    void describe(const Model& model, const SimTK::State& state,
                  nlohmann::json& out) const override;

    /// Attaches the command source of the motor called `motor` (while the system is being built;
    /// `command` must live as long as the system, e.g. inside another Simbody element).
    static void attachCommand(SystemBuilder& builder, const std::string& motor,
                              const MotorCommand* command);

    class Handle {
    public:
        MotorTorques calcTorques(const SimTK::State& state) const;

    private:
        friend class Motor;
        explicit Handle(const MotorImpl* impl) : m_impl(impl) {}
        const MotorImpl* m_impl;
    };
    Handle bind(const Model& model) const;
    Handle bind(const SystemBuilder& built) const;

    static std::shared_ptr<const AttributeTable> attributes();
    /// angle, speed, command, torque (the active torque sat(u)), damping_torque,
    /// friction_torque, total_torque.
    static std::shared_ptr<const OutputTable> outputs();

private:
    std::string m_joint;
};

}  // namespace handexo
