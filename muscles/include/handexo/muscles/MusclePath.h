#pragma once
/// \file
/// A muscle path bound to a built system: straight segments between points fixed on bodies.
///
/// \par Frames
/// G is ground; B the body a path point P is fixed on. Positions, directions and axes are in G.
///
/// \par Theory
/// L = sum_k |p_{k+1} - p_k|. With e_k the unit vector of segment k (from point k to k+1) and
/// g_j = e_{j-1} - e_j the net pull direction at point j (e_{-1} = e_{n-1} = 0),
/// dL/dt = sum_j v_j . g_j. For a revolute mobilizer with unit axis w through o (both in G), every
/// point outboard of it moves with dp/dq = w x (p - o), so dL/dq = w . sum_{j outboard} (p_j - o) x
/// g_j exactly, and the moment arm is r = -dL/dq (positive when tension turns the coordinate the
/// positive way: flexors have r > 0 about a flexion coordinate). The coordinates reported are
/// those of the mobilizers on the tree path between the path's bodies (below their lowest common
/// ancestor); no other coordinate changes L.
///
/// \par Scope
/// No wrapping surfaces and no conditional via points: with points dense around the joints the
/// straight segments give the moment arms of the Lee et al. hand model within MCP 0-25 deg
/// (shared/reference/model-parameters.md 4.1). Every spanned coordinate must be on a pin
/// mobilizer (PinJoint, TwoAxisJoint); binding throws std::logic_error otherwise.
///
/// Names are resolved once by bind(); evaluation looks nothing up by name and fetches each body
/// transform once when the points of a body are consecutive (as in every anatomical path).

#include <string>
#include <vector>

#include "handexo/base/Attribute.h"
#include "handexo/muscles/PathPointSpec.h"

namespace SimTK {
class State;
class SimbodyMatterSubsystem;
}  // namespace SimTK

namespace handexo {

class SystemBuilder;

/// The path at one State, as calcGeometry fills it. Reuse one object to avoid allocations.
struct PathGeometry {
    double length = 0;               ///< L, m
    double lengtheningSpeed = 0;     ///< dL/dt, m/s (0 unless asked for)
    std::vector<double> momentArms;  ///< r_i = -dL/dq_i, m, in coordinateNames() order
    std::vector<Vec3> points;        ///< p_G of every path point, m
    std::vector<Vec3> directions;    ///< e_k, unit vector of segment k (point k -> k+1), in G
};

class MusclePath {
public:
    /// Resolves the bodies of `points` and the spanned coordinates in `built` (a SystemBuilder
    /// whose path bodies exist: Model::built(), or the builder inside addToSystem). Throws
    /// std::out_of_range for an unknown body and std::logic_error for fewer than two points or a
    /// spanned coordinate that is not on a pin.
    static MusclePath bind(const SystemBuilder& built, const std::vector<PathPointSpec>& points);

    int getNumPoints() const { return static_cast<int>(m_points.size()); }
    /// Names of the spanned coordinates, in the model's coordinate order.
    const std::vector<std::string>& getCoordinateNames() const { return m_coordinateNames; }
    /// Index of `name` in getCoordinateNames(), or -1 when the path does not span it.
    int findCoordinate(const std::string& name) const;
    /// Simbody MobilizedBodyIndex of the body carrying point `i`.
    int getPointBody(int i) const { return m_bodies[m_points[i].slot]; }
    /// Location of point `i` in its body frame, m.
    const Vec3& getPointLocation(int i) const { return m_points[i].location; }

    /// L at `state` (realized to Position), m.
    double calcLength(const SimTK::State& state) const;
    /// dL/dt at `state` (realized to Velocity), m/s.
    double calcLengtheningSpeed(const SimTK::State& state) const;
    /// Length, points, directions and moment arms at `state` (Position); also the lengthening
    /// speed when `withSpeed` (then Velocity is needed).
    void calcGeometry(const SimTK::State& state, PathGeometry& out, bool withSpeed = true) const;

private:
    struct Point {
        int slot = 0;            // index into m_bodies
        Vec3 location{0, 0, 0};  // p_Bo_P in B, m
    };
    struct Coordinate {
        int mobilizer = 0;           // MobilizedBodyIndex of the pin
        std::vector<char> outboard;  // per point: 1 when the point moves with this pin
    };

    const SimTK::SimbodyMatterSubsystem* m_matter = nullptr;
    std::vector<int> m_bodies;  // distinct MobilizedBodyIndex values, in path order
    std::vector<Point> m_points;
    std::vector<Coordinate> m_coordinates;
    std::vector<std::string> m_coordinateNames;
};

}  // namespace handexo
