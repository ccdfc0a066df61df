#pragma once
/// \file
/// What a point of a wrapped path is (WrappedPath.h, MusclePath.h).

namespace handexo {

/// A path point, or a wrap's tangent point R1, a point on its surface between R1 and R2 (for
/// drawing), or its tangent point R2.
enum class WrappedPointKind { PathPoint, TangentPoint1, SurfacePoint, TangentPoint2 };

}  // namespace handexo
