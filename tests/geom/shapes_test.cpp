#include "sacnav/geom/shapes.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "sacnav/core/rng.hpp"

namespace sacnav {
namespace {

constexpr double kTol = 1e-12;

TEST(RayCircle, HitsNearSurfaceHeadOn) {
  EXPECT_NEAR(ray_circle({0, 0}, {1, 0}, {{2, 0}, 0.5}), 1.5, kTol);
}

TEST(RayCircle, TangentRayGrazes) {
  // Ray along y = 0.5 touches the circle of radius 0.5 at (2, 0.5).
  EXPECT_NEAR(ray_circle({0, 0.5}, {1, 0}, {{2, 0}, 0.5}), 2.0, 1e-6);
}

TEST(RayCircle, MissesWhenOffsetBeyondRadius) {
  EXPECT_EQ(ray_circle({0, 0.6}, {1, 0}, {{2, 0}, 0.5}), kNoHit);
}

TEST(RayCircle, CircleBehindIsNotHit) {
  EXPECT_EQ(ray_circle({0, 0}, {1, 0}, {{-2, 0}, 0.5}), kNoHit);
}

TEST(RayCircle, OriginInsideReadsZero) {
  EXPECT_EQ(ray_circle({2.1, 0}, {1, 0}, {{2, 0}, 0.5}), 0.0);
}

TEST(RaySegment, HitsCrossingSegment) {
  EXPECT_NEAR(ray_segment({0, 0}, {1, 0}, {1, -1}, {1, 1}), 1.0, kTol);
}

TEST(RaySegment, DiagonalHitDistance) {
  const double s = std::sqrt(0.5);
  EXPECT_NEAR(ray_segment({0, 0}, {s, s}, {2, -5}, {2, 5}), 2.0 * std::sqrt(2.0), 1e-12);
}

TEST(RaySegment, MissesPastTheEnd) {
  EXPECT_EQ(ray_segment({0, 0}, {1, 0}, {1, 0.1}, {1, 1}), kNoHit);
}

TEST(RaySegment, SegmentBehindIsNotHit) {
  EXPECT_EQ(ray_segment({0, 0}, {1, 0}, {-1, -1}, {-1, 1}), kNoHit);
}

TEST(RaySegment, ParallelOffTheLineNeverHits) {
  EXPECT_EQ(ray_segment({0, 0}, {1, 0}, {1, 0.5}, {3, 0.5}), kNoHit);
}

TEST(RaySegment, ParallelOnTheLineHitsNearEndpoint) {
  EXPECT_NEAR(ray_segment({0, 0}, {1, 0}, {3, 0}, {1, 0}), 1.0, kTol);
}

TEST(RaySegment, HitsEndpointExactly) {
  EXPECT_NEAR(ray_segment({0, 0}, {1, 0}, {1, 0}, {1, 1}), 1.0, kTol);
}

TEST(RayPolygon, BoxFrontFace) {
  const Polygon box = box_polygon({2, 0}, 1.0, 1.0, 0.0);
  EXPECT_NEAR(ray_polygon({0, 0}, {1, 0}, box), 1.5, kTol);
}

TEST(RayPolygon, RotatedBoxCorner) {
  // A unit box rotated 45 degrees presents its corner at x = 2 - sqrt(0.5).
  const Polygon box = box_polygon({2, 0}, 1.0, 1.0, kPi / 4);
  EXPECT_NEAR(ray_polygon({0, 0}, {1, 0}, box), 2.0 - std::sqrt(0.5), 1e-12);
}

TEST(RayPolygon, InsideReadsZero) {
  const Polygon box = box_polygon({0, 0}, 1.0, 1.0, 0.3);
  EXPECT_EQ(ray_polygon({0.1, 0.1}, {1, 0}, box), 0.0);
}

TEST(RayPolygon, ConcavePolygonNearestEdge) {
  // A "C" shape open to the left; a ray from inside the notch hits the notch's back wall.
  Polygon c{{{0, 0}, {3, 0}, {3, 3}, {0, 3}, {0, 2}, {2, 2}, {2, 1}, {0, 1}}};
  ASSERT_TRUE(is_simple(c));
  EXPECT_NEAR(ray_polygon({-1, 1.5}, {1, 0}, c), 3.0, kTol);
  EXPECT_NEAR(ray_polygon({-1, 0.5}, {1, 0}, c), 1.0, kTol);
}

TEST(RayArena, DistanceToBorderFromInside) {
  EXPECT_NEAR(ray_arena({0.5, 0}, {1, 0}, 2.0, 2.0), 1.5, kTol);
  EXPECT_NEAR(ray_arena({0, 0}, {0, -1}, 2.0, 1.0), 1.0, kTol);
  EXPECT_EQ(ray_arena({3, 0}, {1, 0}, 2.0, 2.0), 0.0);
}

TEST(PointInPolygon, WindingDoesNotMatter) {
  Polygon ccw{{{0, 0}, {1, 0}, {1, 1}, {0, 1}}};
  Polygon cw{{{0, 0}, {0, 1}, {1, 1}, {1, 0}}};
  EXPECT_TRUE(point_in_polygon({0.5, 0.5}, ccw));
  EXPECT_TRUE(point_in_polygon({0.5, 0.5}, cw));
  EXPECT_FALSE(point_in_polygon({1.5, 0.5}, cw));
  EXPECT_GT(signed_area(ccw), 0.0);
  EXPECT_LT(signed_area(cw), 0.0);
}

TEST(DiscTouches, CircleAtExactContactCounts) {
  EXPECT_TRUE(disc_touches_circle({0, 0}, 0.5, {{1.0, 0}, 0.5}));
  EXPECT_FALSE(disc_touches_circle({0, 0}, 0.5, {{1.0001, 0}, 0.5}));
}

TEST(DiscTouches, PolygonEdgeCornerAndInside) {
  const Polygon box = box_polygon({0, 0}, 2.0, 2.0, 0.0);
  EXPECT_TRUE(disc_touches_polygon({1.4, 0}, 0.5, box));     // near an edge
  EXPECT_FALSE(disc_touches_polygon({1.6, 0}, 0.5, box));    // clear of it
  EXPECT_FALSE(disc_touches_polygon({1.4, 1.4}, 0.5, box));  // corner at 0.566
  EXPECT_TRUE(disc_touches_polygon({1.3, 1.3}, 0.5, box));   // corner at 0.424
  EXPECT_TRUE(disc_touches_polygon({0, 0}, 0.01, box));      // inside
}

TEST(IsSimple, RejectsBowTieAndRepeatedPoints) {
  EXPECT_FALSE(is_simple(Polygon{{{0, 0}, {1, 1}, {1, 0}, {0, 1}}}));
  EXPECT_FALSE(is_simple(Polygon{{{0, 0}, {1, 0}, {1, 0}, {0, 1}}}));
  EXPECT_FALSE(is_simple(Polygon{{{0, 0}, {1, 0}, {2, 0}}}));  // zero area
  EXPECT_TRUE(is_simple(Polygon{{{0, 0}, {1, 0}, {0.5, 0.2}}}));
}

// Point-to-arc distance against the minimum over 5001 poses along the path (the oracle is at
// most half a pose spacing above the true value), for both turning directions, straight paths,
// near-straight ones, sweeps past a full turn and points on every side, including the centre.
TEST(PointArcDistance, MatchesADenselySampledPath) {
  Rng rng(7);
  constexpr int kPoses = 5000;
  for (int trial = 0; trial < 2000; ++trial) {
    const int kind = trial % 5;
    const double length = rng.uniform(0.0, 1.5);
    double curvature = rng.uniform(-8.0, 8.0);
    if (kind == 1) curvature = 0.0;
    if (kind == 2) curvature = rng.uniform(-1e-6, 1e-6);
    if (kind == 3) curvature = (trial % 2 ? 1 : -1) * rng.uniform(4.5, 9.0);  // sweeps > 2 pi
    Vec2 p{rng.uniform(-1.5, 1.5), rng.uniform(-1.5, 1.5)};
    if (kind == 4 && std::abs(curvature) > 0.1) p = {0.0, 1.0 / curvature};  // the centre
    double oracle = std::numeric_limits<double>::infinity();
    for (int j = 0; j <= kPoses; ++j) {
      const double s = length * j / kPoses;
      Vec2 c{s, 0.0};
      if (std::abs(curvature * s) > 1e-12) {
        const double half = std::sin(0.5 * curvature * s);  // 1 - cos without cancellation
        c = {std::sin(curvature * s) / curvature, 2.0 * half * half / curvature};
      }
      oracle = std::min(oracle, norm(p - c));
    }
    const double exact = point_arc_distance(p, curvature, length);
    EXPECT_LE(exact, oracle + 1e-9) << "curvature " << curvature << " length " << length;
    EXPECT_GE(exact, oracle - 0.5 * length / kPoses - 1e-9)
        << "curvature " << curvature << " length " << length << " p " << p.x << "," << p.y;
  }
}

TEST(PointArcDistance, EndsAndCentre) {
  // A quarter circle of radius 1 counter-clockwise from the origin ends at (1, 1).
  const double quarter = 0.5 * kPi;
  EXPECT_NEAR(point_arc_distance({0.0, 1.0}, 1.0, quarter), 1.0, kTol);    // the centre
  EXPECT_NEAR(point_arc_distance({2.0, 1.0}, 1.0, quarter), 1.0, kTol);    // beyond the arc
  EXPECT_NEAR(point_arc_distance({1.0, 2.0}, 1.0, quarter), 1.0, kTol);    // past the end
  EXPECT_NEAR(point_arc_distance({-1.0, 0.0}, 1.0, quarter), 1.0, kTol);   // behind the start
  EXPECT_NEAR(point_arc_distance({1.0, -1.0}, -1.0, quarter), 0.0, kTol);  // clockwise end
  EXPECT_NEAR(point_arc_distance({0.5, 0.3}, 0.0, 2.0), 0.3, kTol);        // straight
  EXPECT_NEAR(point_arc_distance({3.0, 0.0}, 0.0, 2.0), 1.0, kTol);
  EXPECT_NEAR(point_arc_distance({0.7, 0.2}, 0.0, 0.0), norm(Vec2{0.7, 0.2}), kTol);  // no motion
}

TEST(WrapAngle, RangeIsHalfOpen) {
  EXPECT_NEAR(wrap_angle(3 * kPi), kPi, 1e-12);
  EXPECT_NEAR(wrap_angle(-kPi), kPi, 1e-12);
  EXPECT_NEAR(wrap_angle(2 * kPi + 0.1), 0.1, 1e-12);
  EXPECT_NEAR(wrap_angle(-0.1), -0.1, 1e-15);
}

}  // namespace
}  // namespace sacnav
