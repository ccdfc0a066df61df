#pragma once
/// \file
/// How a named body of the model moves in the Simbody system. Most bodies are Simbody mobilized
/// bodies. A geared follower is not: it turns about an axis fixed on a carrier body by a fixed
/// multiple of one coordinate of another body (the driver), q_follower = ratio * q_driver, so a
/// gear train costs no constraint (GearTrain form="reduced"). Components that touch bodies (ring
/// bushings, markers, controllers) go through a BodyFrame and work with either kind; muscle paths
/// and joints need mobilized bodies.
///
/// Frames: G ground, C the carrier's body frame, A the follower's axis frame on C (it turns about
/// A's z), B the follower's body frame. X_GB = X_GC * X_CA * Rz(ratio * q_driver) * X_AB.
/// This header includes Simbody; include it from .cpp files only.

#include <Simbody.h>

namespace handexo {

/// The kinematic tie of a geared follower to its driver.
struct GearFollower {
    SimTK::MobilizedBodyIndex driver;  ///< the mobilized body whose coordinate drives it
    int driverQ = 0;                   ///< which q (and u) of the driver's mobilizer
    double ratio = 1;                  ///< follower angle / driver coordinate, dimensionless
    SimTK::Transform X_CA;             ///< the axis frame on the carrier (axis = A's z)
    SimTK::Transform X_AB;             ///< the follower's body frame in A at angle 0
    SimTK::MassProperties mass{0, SimTK::Vec3(0), SimTK::Inertia(0)};  ///< about Bo, in B
};

/// Where a body is and how it moves at one state, computed once (BodyFrame::calcPlacement) for
/// several station queries. In G; m, m/s, rad/s.
struct BodyPlacement {
    SimTK::Transform X_GB;         ///< the body's pose
    SimTK::Vec3 carrierOrigin{0};  ///< the mobilized body's (or carrier's) origin
    SimTK::SpatialVec carrierVelocity{SimTK::Vec3(0), SimTK::Vec3(0)};  ///< its w and v
    SimTK::Vec3 axisPoint{0}, axis{0};  ///< a follower's axis (a point, the unit direction)
    double rate = 0;                    ///< a follower's turning rate about it (0 otherwise)

    /// w_GB.
    SimTK::Vec3 angularVelocity() const;
    /// Velocity of the point p_B of B.
    SimTK::Vec3 stationVelocity(const SimTK::Vec3& p_B) const;
};

class BodyFrame {
public:
    /// A Simbody mobilized body (ground included).
    static BodyFrame mobilized(SimTK::MobilizedBodyIndex body);
    /// A follower on `carrier`, driven as `gear` says.
    static BodyFrame follower(SimTK::MobilizedBodyIndex carrier, const GearFollower& gear);

    bool isFollower() const { return m_follower; }
    /// The mobilized body itself, or a follower's carrier.
    SimTK::MobilizedBodyIndex carrier() const { return m_carrier; }
    /// The follower's tie (a follower only).
    const GearFollower& gear() const { return m_gear; }

    /// X_GB (state realized to Position).
    SimTK::Transform calcPose(const SimTK::SimbodyMatterSubsystem& matter,
                              const SimTK::State& state) const;
    /// A follower's angle about its axis, ratio * q_driver, rad (a follower only).
    double calcFollowerAngle(const SimTK::SimbodyMatterSubsystem& matter,
                             const SimTK::State& state) const;
    /// The axis frame in ground, X_GA (a follower only; Position).
    SimTK::Transform calcAxisFrame(const SimTK::SimbodyMatterSubsystem& matter,
                                   const SimTK::State& state) const;
    /// Where B is and how it moves (state realized to Velocity).
    BodyPlacement calcPlacement(const SimTK::SimbodyMatterSubsystem& matter,
                                const SimTK::State& state) const;
    /// Applies force f_G (in G, N) at the point p_B of B, placed at `at`. On a follower it is the
    /// force's virtual work split exactly: f_G at that point of the carrier, and the moment about
    /// the axis times `ratio` on the driver's mobility.
    void applyForceToStation(const SimTK::SimbodyMatterSubsystem& matter, const SimTK::State& state,
                             const BodyPlacement& at, const SimTK::Vec3& p_B,
                             const SimTK::Vec3& f_G, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                             SimTK::Vector& mobilityForces) const;

private:
    BodyFrame() = default;
    // X_GB of a follower whose carrier is at X_GC, turned by `angle` about its axis
    SimTK::Transform followerPose(const SimTK::Transform& X_GC, double angle) const;
    bool m_follower = false;
    SimTK::MobilizedBodyIndex m_carrier;
    GearFollower m_gear;
};

/// The inertia that a follower of mass properties `mass` (about Bo, in B), turning about the axis
/// of X_AB's A frame with `ratio` times the driver's speed, adds to the driver: ratio^2 times its
/// moment of inertia about its axis, kg m^2.
double reflectedInertia(const GearFollower& gear);

/// True when `body` is ground or joined to ground by welds only.
bool isFixedToGround(const SimTK::SimbodyMatterSubsystem& matter, SimTK::MobilizedBodyIndex body);

}  // namespace handexo
