#pragma once
// A muscle path resolved against a built system, once (MusclePath::bind): what the evaluation
// of the path at a state reads and nothing it computes. Private to muscles; includes Simbody.

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "PathWrapRange.h"
#include "handexo/core/ScalarFunction.h"
#include "handexo/core/SystemBuilder.h"
#include "handexo/muscles/PathPointSpec.h"
#include "handexo/muscles/WrappedPath.h"

namespace handexo::detail {

/// Where a generalized force on a coordinate goes: the mobility of its independent coordinate
/// (a geared follower's driver) and dq / dq_independent.
struct MobilityTarget {
    SimTK::MobilizedBodyIndex mobilizer;
    int uInMobilizer = 0;
    double ratio = 1;
    int spanned = -1;  // the independent coordinate's index among the path's spanned ones

    /// Its index in the State's u (state realized to Model or later).
    SimTK::UIndex uIndex(const SimTK::SimbodyMatterSubsystem& matter,
                         const SimTK::State& state) const {
        return SimTK::UIndex(matter.getMobilizedBody(mobilizer).getFirstUIndex(state) +
                             uInMobilizer);
    }
};

/// A coordinate a conditional or moving point reads.
struct PointCoordinate {
    CoordinateHandle handle;  // q and qdot (a follower's through its driver)
    double rangeMin = -SimTK::Infinity, rangeMax = SimTK::Infinity;  // the coordinate's range
    MobilityTarget target;
};

/// One axis of a moving point: x, y or z in B as a function of a coordinate (or f(0)).
struct MovingAxis {
    std::shared_ptr<const ScalarFunction> function;
    bool hasCoordinate = false;
    PointCoordinate coordinate;
};

/// One point of the muscle's list.
struct BoundPoint {
    PathPointKind kind = PathPointKind::Fixed;
    int slot = 0;             // index into BoundPath::bodies
    SimTK::Vec3 location{0};  // Fixed, Conditional: p_Bo_P in B, m
    // Conditional: in the path while lo - 1e-5 <= q <= hi + 1e-5 (OpenSim's tolerance)
    PointCoordinate condition;
    double lo = 0, hi = 0;
    std::array<MovingAxis, 3> axes;  // Moving
};

/// One wrap of the path.
struct BoundWrap {
    WrapSurface surface;
    int slot = 0;           // the body the surface is on
    SimTK::Transform X_BW;  // its frame in that body, m
    EllipsoidWrapMethod method = EllipsoidWrapMethod::Hybrid;
    PathWrapRange range;  // 1-based over the muscle's points
    bool active = true;   // an inactive wrap object is skipped
};

/// A coordinate whose change changes the length.
struct SpannedCoordinate {
    std::string name;
    MobilityTarget mobility;     // its own mobility (ratio 1)
    bool isPin = false;          // moment arm in closed form; else from the system Jacobian
    std::vector<char> outboard;  // per mobilized body: a path body that moves with it
};

struct BoundPath {
    const SimTK::SimbodyMatterSubsystem* matter = nullptr;
    std::vector<SimTK::MobilizedBodyIndex> bodies;  // distinct bodies: points' then wraps'
    std::vector<BoundPoint> points;                 // the muscle's list, in file order
    std::vector<BoundWrap> wraps;                   // in file order
    std::vector<SpannedCoordinate> coordinates;     // in the model's coordinate order
    std::vector<std::string> coordinateNames;
    bool hasMovingPoints = false;
    bool hasGeneralCoordinates = false;  // a spanned coordinate not on a pin

    const SimTK::MobilizedBody& body(int slot) const {
        return matter->getMobilizedBody(bodies[slot]);
    }
};

}  // namespace handexo::detail
