#pragma once
/// \file
/// What drives a Motor: anything that can say, at a State, which torque it commands (N*m). A
/// controller implements it and attaches itself to the motor while the system is built.

namespace SimTK {
class State;
}

namespace handexo {

class MotorCommand {
public:
    virtual ~MotorCommand() = default;
    /// Commanded motor torque at `state` (N*m), before the motor's torque limit.
    virtual double calcCommandedTorque(const SimTK::State& state) const = 0;
};

}  // namespace handexo
