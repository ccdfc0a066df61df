#pragma once
// The children of a muscle's path (PathPoint, ConditionalPathPoint, MovingPathPoint, PathWrap):
// their attribute tables, their checks and the names they refer to, each problem reported at
// its element's line. Used by Muscle. Private to muscles.

#include <memory>
#include <string>
#include <vector>

#include "handexo/base/Component.h"
#include "handexo/muscles/PathPointSpec.h"
#include "handexo/muscles/PathWrapSpec.h"

namespace handexo {
class WrapObject;
}

namespace handexo::detail {

/// The attributes of a path point element of `kind`.
std::shared_ptr<const AttributeTable> pathPointTable(PathPointKind kind);
/// The attributes of a <PathWrap>.
std::shared_ptr<const AttributeTable> pathWrapTable();

/// "ConditionalPathPoint 3": the element and its 1-based position in the muscle's list.
std::string describePoint(const std::vector<PathPointSpec>& points, std::size_t k);

/// At least two points always in the path, no repeated fixed point, ranges, functions, wrap
/// methods and ranges.
void validatePath(const Component& muscle, const std::vector<PathPointSpec>& points,
                  const std::vector<PathWrapSpec>& wraps, Diagnostics& diagnostics);

/// What a path refers to, resolved: the wrap object of each wrap (nullptr when it names none)
/// and the joints that create the coordinates its points read.
struct PathReferences {
    std::vector<const WrapObject*> wrapObjects;
    std::vector<std::string> joints;
};

/// Resolves (and reports, with a did-you-mean) the points' bodies and coordinates and the wraps'
/// objects.
PathReferences connectPath(const Component& muscle, const std::vector<PathPointSpec>& points,
                           const std::vector<PathWrapSpec>& wraps, ConnectContext& context);

}  // namespace handexo::detail
