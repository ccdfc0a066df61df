#pragma once
/// \file
/// Magnitudes that no model of this framework reaches, used as the upper bounds of the attribute
/// tables (so `handexo schema` shows them and a value beyond is an error at its FILE:LINE, before
/// Simbody sees it). They are far above anything physical for a hand, an exoskeleton or any
/// bench-top device, and far below where the arithmetic breaks (a square of 1e300 is infinite,
/// so Simbody's checks of a shifted inertia or a unit vector throw). Each is in SI units.

namespace handexo::limits {

/// m: a position or length (a hand is 0.2 m long)
constexpr double kLength = 100;
/// kg: a body's mass
constexpr double kMass = 1e4;
/// kg*m^2: an inertia element
constexpr double kInertia = 1e4;
/// rad: a joint range or offset (a thousand radians is 160 turns)
constexpr double kAngle = 1e3;
/// N: a force, a muscle's or a sensor's
constexpr double kForce = 1e6;
/// N*m: a torque
constexpr double kTorque = 1e4;
/// m/s^2: an acceleration (100 g)
constexpr double kAcceleration = 1e3;
/// N/m: a translational stiffness (a steel bar of 1 cm^2 and 1 cm is 2e9 N/m; finger pads and
/// rings are 1e2-1e4)
constexpr double kStiffness = 1e8;
/// N*s/m: a translational damping
constexpr double kDamping = 1e6;
/// N*m/rad: a rotational stiffness or gain
constexpr double kRotationalStiffness = 1e6;
/// N*m*s/rad: a rotational damping or derivative gain
constexpr double kRotationalDamping = 1e4;
/// Hz: a sampling or control rate. Each sample of a sampled controller is a Simbody event that
/// ends an integrator step; beyond 100 kHz a run is all events.
constexpr double kRate = 1e5;
/// rad/s: a joint's speed (~10,000 rpm; a finger flexes at most ~20 rad/s, the exoskeleton's
/// motor turns at ~5 rad/s)
constexpr double kSpeed = 1e3;
/// s: a time, delay or period (a day)
constexpr double kTime = 86400;
/// a gear or transmission ratio
constexpr double kRatio = 1e3;

}  // namespace handexo::limits
