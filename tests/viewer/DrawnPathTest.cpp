#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "DrawnPath.h"

using namespace handexo;
using detail::appendDrawnPoints;

namespace {

using K = WrappedPointKind;

// a path along x: points at x = 0, 1, ..., each of the kind given
PathGeometry pathOf(const std::vector<K>& kinds) {
    PathGeometry g;
    for (std::size_t i = 0; i < kinds.size(); ++i) {
        g.points.push_back({double(i), 0, 0});
        g.tags.push_back({kinds[i], 0, 0});
    }
    return g;
}

std::vector<double> xs(const std::vector<double>& flat) {
    std::vector<double> x;
    for (std::size_t i = 0; i < flat.size(); i += 3) x.push_back(flat[i]);
    return x;
}

double polylineLength(const std::vector<double>& flat) {
    double length = 0;
    for (std::size_t i = 3; i < flat.size(); i += 3)
        length += std::hypot(flat[i] - flat[i - 3], flat[i + 1] - flat[i - 2], flat[i + 2] - flat[i - 1]);
    return length;
}

}  // namespace

TEST(DrawnPath, AShortPathIsPaddedWithItsLastPointAndKeepsItsLength) {
    const PathGeometry g = pathOf({K::PathPoint, K::TangentPoint1, K::SurfacePoint,
                                   K::TangentPoint2, K::PathPoint});
    std::vector<double> out;
    appendDrawnPoints(g, 8, out);
    EXPECT_EQ(xs(out), (std::vector<double>{0, 1, 2, 3, 4, 4, 4, 4}));
    EXPECT_EQ(polylineLength(out), 4.0);
}

TEST(DrawnPath, ALongWrapIsThinnedEvenlyKeepingEveryOtherPoint) {
    // 2 path points, R1, 10 surface points, R2: 14 points into 9 leaves room for 4 surface points
    std::vector<K> kinds{K::PathPoint, K::TangentPoint1};
    kinds.insert(kinds.end(), 10, K::SurfacePoint);
    kinds.insert(kinds.end(), {K::TangentPoint2, K::PathPoint});
    const PathGeometry g = pathOf(kinds);
    std::vector<double> out;
    appendDrawnPoints(g, 9, out);
    const std::vector<double> x = xs(out);
    ASSERT_EQ(x.size(), 9u);
    // the ends and both tangent points stay, in order; the surface points are 4 of the 10
    EXPECT_EQ(x.front(), 0);
    EXPECT_EQ(x[1], 1);
    EXPECT_EQ(x[x.size() - 2], 12);
    EXPECT_EQ(x.back(), 13);
    EXPECT_TRUE(std::is_sorted(x.begin(), x.end()));
    EXPECT_EQ(std::adjacent_find(x.begin(), x.end()), x.end()) << "no point repeated";
    // spread: no two kept surface points closer than 2 apart (10 into 4)
    for (std::size_t k = 3; k + 2 < x.size(); ++k) EXPECT_GE(x[k] - x[k - 1], 2);
}

TEST(DrawnPath, MorePointsThanRoomThatAreNotSurfacePointsIsAnError) {
    const PathGeometry g = pathOf({K::PathPoint, K::PathPoint, K::PathPoint});
    std::vector<double> out;
    EXPECT_THROW(appendDrawnPoints(g, 2, out), std::logic_error);
}
