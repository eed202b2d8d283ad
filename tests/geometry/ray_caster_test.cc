// The ray caster against answers worked out by hand: rays on a tilted triangle at known
// distances, misses, both sides, occlusion short of and beyond a hit, and packets that agree
// with single rays.
#include "benthic/geometry/ray_caster.h"

#include <gtest/gtest.h>

#include <optional>

namespace benthic {
namespace {

// Face 0: a decoy far away. Face 1: the triangle (0,0,1), (2,0,0), (0,2,0) on the plane
// x + y + 2z = 2 (every coordinate exact in single precision).
TriangleMesh TiltedTriangle() {
  TriangleMesh m;
  m.vertices = {{10, 10, 0}, {11, 10, 0}, {10, 11, 0}, {0, 0, 1}, {2, 0, 0}, {0, 2, 0}};
  m.faces = {{0, 1, 2}, {3, 4, 5}};
  return m;
}

// The distance along a unit direction to the plane x + y + 2z = 2.
double PlaneDistance(const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
  return (2 - o.x() - o.y() - 2 * o.z()) / (d.x() + d.y() + 2 * d.z());
}

TEST(RayCaster, HitsAKnownTriangleAtAKnownDistance) {
  const TriangleMesh mesh = TiltedTriangle();
  const RayCaster caster(mesh);
  EXPECT_EQ(&caster.Mesh(), &mesh);
  // Straight down from (0.25, 0.25, 3): the plane is at z = 0.75, 2.25 m below.
  const auto down = caster.Cast({0.25, 0.25, 3}, {0, 0, -1});
  ASSERT_TRUE(down.has_value());
  EXPECT_EQ(down->triangle, 1u);
  EXPECT_DOUBLE_EQ(down->distance, 2.25);
  EXPECT_NEAR((down->point - Eigen::Vector3d(0.25, 0.25, 0.75)).norm(), 0, 1e-15);
  // An oblique ray: refined in double precision to the exact plane distance.
  const Eigen::Vector3d origin(0.1, 0.2, 2);
  const Eigen::Vector3d d = Eigen::Vector3d(0.3, -0.1, -1).normalized();
  const auto hit = caster.Cast(origin, d);
  ASSERT_TRUE(hit.has_value());
  EXPECT_EQ(hit->triangle, 1u);
  EXPECT_NEAR(hit->distance, PlaneDistance(origin, d), 1e-14);
  EXPECT_NEAR(hit->point.x() + hit->point.y() + 2 * hit->point.z(), 2, 1e-14);
  // From below, going up: the back side is hit too.
  const auto below = caster.Cast({0.5, 0.5, -1}, {0, 0, 1});
  ASSERT_TRUE(below.has_value());
  EXPECT_DOUBLE_EQ(below->distance, 1.5);  // z = 0.5 at x = y = 0.5
}

TEST(RayCaster, MissesOutsideAndAwayFromTheTriangle) {
  const TriangleMesh mesh = TiltedTriangle();
  const RayCaster caster(mesh);
  EXPECT_FALSE(caster.Cast({0.25, 0.25, 3}, {0, 0, 1}).has_value());   // pointing away
  EXPECT_FALSE(caster.Cast({1.5, 1.5, 3}, {0, 0, -1}).has_value());    // beyond the hypotenuse
  EXPECT_FALSE(caster.Cast({-0.1, 0.5, 3}, {0, 0, -1}).has_value());   // beside the x = 0 edge
  const auto decoy = caster.Cast({10.25, 10.25, 3}, {0, 0, -1});
  ASSERT_TRUE(decoy.has_value());
  EXPECT_EQ(decoy->triangle, 0u);
  EXPECT_DOUBLE_EQ(decoy->distance, 3);
}

TEST(RayCaster, OccludedOnlyBeyondTheFirstSurface) {
  const TriangleMesh mesh = TiltedTriangle();
  const RayCaster caster(mesh);
  const Eigen::Vector3d origin(0.25, 0.25, 3), down(0, 0, -1);  // the surface is 2.25 m away
  EXPECT_TRUE(caster.Occluded(origin, down, 2.3));
  EXPECT_TRUE(caster.Occluded(origin, down, 100));
  EXPECT_FALSE(caster.Occluded(origin, down, 2.2));
  EXPECT_FALSE(caster.Occluded(origin, {0, 0, 1}, 100));
  EXPECT_FALSE(caster.Occluded({1.5, 1.5, 3}, down, 100));
}

TEST(RayCaster, PacketsAgreeWithSingleRays) {
  // The plane z = 0 (2 x 2 m) and, above part of it, a small square at z = 0.5 that hides some
  // rays.
  TriangleMesh mesh;
  mesh.vertices = {{-1, -1, 0},       {1, -1, 0},       {1, 1, 0},       {-1, 1, 0},
                   {-0.2, -0.2, 0.5}, {0.2, -0.2, 0.5}, {0.2, 0.2, 0.5}, {-0.2, 0.2, 0.5}};
  for (auto& v : mesh.vertices) v = v.cast<float>().cast<double>();  // what Embree holds
  mesh.faces = {{0, 1, 2}, {0, 2, 3}, {4, 5, 6}, {4, 6, 7}};
  const RayCaster caster(mesh);
  // 16 rays from above, fanned out so that some hit the square, some the plane, some nothing.
  Eigen::Vector3d origins[16], directions[16];
  double lengths[16];
  for (int i = 0; i < 16; ++i) {
    origins[i] = Eigen::Vector3d(0.013 + 0.05 * (i % 4), -0.03 * (i / 4), 1.5);  // off the diagonals
    directions[i] = Eigen::Vector3d(0.35 * (i % 4 - 1.5), 0.35 * (i / 4 - 1.5), -1).normalized();
    if (i == 5) directions[i] = Eigen::Vector3d(0, 0, 1);  // upwards: no hit
    lengths[i] = 1.2 + 0.1 * i;
  }
  for (int count : {1, 7, 16}) {
    SCOPED_TRACE(count);
    std::optional<RayHit> exact[16], fast[16];
    caster.CastPacket(origins, directions, count, exact, true);
    caster.CastPacket(origins, directions, count, fast, false);
    bool occluded[16];
    caster.OccludedPacket(origins, directions, lengths, count, occluded);
    int hits = 0, on_square = 0, blocked = 0;
    for (int i = 0; i < count; ++i) {
      const auto single = caster.Cast(origins[i], directions[i]);
      ASSERT_EQ(single.has_value(), exact[i].has_value()) << "ray " << i;
      ASSERT_EQ(single.has_value(), fast[i].has_value()) << "ray " << i;
      EXPECT_EQ(occluded[i], caster.Occluded(origins[i], directions[i], lengths[i])) << i;
      blocked += occluded[i];
      if (!single) continue;
      ++hits;
      on_square += single->point.z() > 0.25;
      EXPECT_EQ(exact[i]->triangle, single->triangle);
      EXPECT_EQ(exact[i]->distance, single->distance);  // the same double-precision refinement
      EXPECT_EQ(exact[i]->point, single->point);
      EXPECT_NEAR(fast[i]->distance, single->distance, 1e-6 * single->distance);
      EXPECT_LT((fast[i]->point - single->point).norm(), 1e-6);
    }
    if (count == 16) {  // the rays cover all the cases
      EXPECT_GT(on_square, 0);
      EXPECT_GT(hits - on_square, 0);
      EXPECT_LT(hits, count);
      EXPECT_GT(blocked, 0);
      EXPECT_LT(blocked, count);
    }
  }
}

}  // namespace
}  // namespace benthic
