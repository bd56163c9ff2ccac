// Solid obstacles (geometry/obstacles.hpp), plane patches with exact edges, and the wall normals
// of geometry/wall_surface.hpp. References: the geometry itself — every particle inside the solid
// at a depth (k + 1/2)·dp below its nearest face, none outside; exact counts for sides that are
// multiples of dp (the skin of L cells inside the box's lattice); normals along the face normal
// (towards the fluid) or through the edge behind a corner. Tolerance kPos: rounding of
// coordinates built from dp.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>

#include "core/error.hpp"
#include "geometry/obstacles.hpp"
#include "geometry/wall_surface.hpp"
#include "geometry/walls.hpp"
#include "point_checks.hpp"

using namespace seiche;
using namespace seiche::geometry;

namespace {

constexpr double kPos = 1e-9;
constexpr double kDp = 0.05;

// Depth of p below the nearest face of box b (p inside; 2D: the x and z faces).
double depth_in(const Box& b, const Vec3& p, int dim) {
  double d = INFINITY;
  for (int a = 0; a < 3; ++a) {
    if (dim == 2 && a == 1) continue;
    d = std::min({d, p[a] - b.min[a], b.max[a] - p[a]});
  }
  return d;
}

bool at_layer_depth(double d, double dp, int layers) {
  const double k = d / dp - 0.5;
  return std::abs(k - std::round(k)) < kPos && std::round(k) >= 0 && std::round(k) < layers;
}

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "";
}

class SolidBoxTest : public ::testing::TestWithParam<std::tuple<int, int>> {};
INSTANTIATE_TEST_SUITE_P(DimAndLayers, SolidBoxTest,
                         ::testing::Combine(::testing::Values(2, 3), ::testing::Values(1, 3)));

}  // namespace

// Reference: a box of n_a = a/dp cells per axis has the skin prod(n) - prod(n - 2L) cells.
TEST_P(SolidBoxTest, ParticlesOnlyInsideAtHalfSpacingDepths) {
  const auto [dim, layers] = GetParam();
  const Box box{Vec3(0.2, 0.1, 0.0), Vec3(0.6, 0.45, 0.3)};  // 8 x 7 x 6 cells
  const auto points = solid_box_walls({box}, kDp, dim, {layers, false});
  long full = 1, core = 1;
  for (int a = 0; a < 3; ++a) {
    if (dim == 2 && a == 1) continue;
    const long n = std::lround((box.max[a] - box.min[a]) / kDp);
    full *= n;
    core *= std::max(0L, n - 2L * layers);
  }
  EXPECT_EQ(static_cast<long>(points.size()), full - core);
  for (const Vec3& p : points) {
    ASSERT_TRUE(inside(SolidBox{box}, p, dim)) << p.transpose();
    EXPECT_TRUE(at_layer_depth(depth_in(box, p, dim), kDp, layers)) << p.transpose();
    if (dim == 2) {
      EXPECT_EQ(p.y(), 0.0);
    }
  }
  EXPECT_GT(test::min_spacing(points), kDp * (1.0 - kPos));
}

// Staggered: odd layers shifted by half a spacing, still inside, nothing on the surface.
TEST(SolidBox, StaggeredLayersStayInside) {
  const Box box{Vec3(0.0, 0.0, 0.0), Vec3(0.4, 0.3, 0.3)};
  for (int dim : {2, 3}) {
    const auto points = solid_box_walls({box}, kDp, dim, {3, true});
    ASSERT_FALSE(points.empty());
    for (const Vec3& p : points) {
      ASSERT_TRUE(inside(SolidBox{box}, p, dim)) << p.transpose();
      EXPECT_GE(depth_in(box, p, dim), 0.5 * kDp - kPos);
    }
    EXPECT_GT(test::min_spacing(points), merge_tolerance(kDp, {3, true}));
  }
}

TEST(SolidCylinder, RingsInsideAtHalfSpacingDepths) {
  const SolidCylinder c{{Vec3(0.5, 0.5, 0.0), 0.2, 0.4}, true, false};  // standing on a floor
  const int layers = 2;
  const auto points = solid_cylinder_walls(c, kDp, 3, {layers, false});
  int side = 0, cap = 0;
  for (const Vec3& p : points) {
    ASSERT_TRUE(inside(c, p, 3)) << p.transpose();
    const double r = std::hypot(p.x() - 0.5, p.y() - 0.5);
    const double to_side = c.cylinder.radius - r, to_top = c.cylinder.height - p.z();
    if (to_top < layers * kDp) {  // the top cap's layers
      EXPECT_TRUE(at_layer_depth(to_top, kDp, layers)) << p.transpose();
      ++cap;
    } else {  // the side's rings, down to the floor (no bottom cap)
      EXPECT_TRUE(at_layer_depth(to_side, kDp, layers)) << p.transpose();
      EXPECT_LT(p.z(), c.cylinder.height - layers * kDp);
      ++side;
    }
  }
  EXPECT_GT(side, 0);
  EXPECT_GT(cap, 0);
  double lowest = INFINITY;
  for (const Vec3& p : points) lowest = std::min(lowest, p.z());
  EXPECT_LT(lowest, kDp);  // the side reaches down to the floor
  EXPECT_GT(test::min_spacing(points), 0.5 * kDp);
}

// 2D: the axial section, a solid rectangle without the left-out cap.
TEST(SolidCylinder, TwoDimensionalSectionIsASolidBox) {
  const SolidCylinder c{{Vec3(0.5, 0.0, 0.0), 0.2, 0.3}, true, true};
  const auto points = solid_cylinder_walls(c, kDp, 2, {2, false});
  const auto reference =
      solid_box_walls({{Vec3(0.3, 0.0, 0.0), Vec3(0.7, 0.0, 0.3)}}, kDp, 2, {2, false});
  EXPECT_TRUE(test::same_set(points, reference, kPos));
}

TEST(SolidObstacles, BadInputIsAnInputError) {
  EXPECT_NE(message_of([] {
              solid_cylinder_walls({{Vec3::Zero(), 0.0, 0.3}}, kDp, 3, {2});
            }).find("radius and height must be positive"),
            std::string::npos);
  EXPECT_NE(message_of([] {
              solid_cylinder_walls({{Vec3::Zero(), -0.1, 0.3}}, kDp, 2, {2});
            }).find("radius and height must be positive"),
            std::string::npos);
  EXPECT_NE(message_of([] {
              solid_box_walls({{Vec3(0.0, 0.0, 0.0), Vec3(-1.0, 1.0, 1.0)}}, kDp, 3, {2});
            }).find("extent along x is empty"),
            std::string::npos);
  EXPECT_NE(message_of([] {
              solid_box_walls({{Vec3::Zero(), Vec3::Ones()}}, kDp, 3, {0});
            }).find("at least 1 particle layer"),
            std::string::npos);
}

// A plane patch with exact edges keeps every particle within the patch; extended edges reach
// L·dp past them (the documented default, so that walls meeting at an edge close it).
TEST(PlaneEdges, ExactEdgesStayWithinThePatch) {
  for (int dim : {2, 3}) {
    Plane plane{Vec3(0.1, 0.2, 0.0), Vec3(0.4, 0.0, 0.0),
                dim == 3 ? Vec3(0.0, 0.3, 0.0) : Vec3::Zero(), Vec3::UnitZ()};
    for (bool extend : {false, true}) {
      plane.extend_edges = extend;
      const auto points = plane_wall(plane, kDp, dim, {3, false});
      double reach = -INFINITY;  // largest distance beyond the patch's edges
      for (const Vec3& p : points) {
        reach = std::max({reach, plane.origin.x() - p.x(), p.x() - (plane.origin.x() + 0.4)});
        if (dim == 3) reach = std::max({reach, 0.2 - p.y(), p.y() - 0.5});
      }
      if (extend) {
        EXPECT_NEAR(reach, 2.5 * kDp, kPos) << dim;  // the outermost of L = 3 cells
      } else {
        EXPECT_NEAR(reach, -0.5 * kDp, kPos) << dim;  // the outermost (i + 1/2) h inside
      }
    }
  }
}

// Normals of a box tank: faces along their normal, at (k + 1/2) dp; the corner region behind an
// edge through the edge itself (the bisector behind a right-angle corner).
TEST(WallNormals, TankBoxFacesAndCorners) {
  const Box box{Vec3::Zero(), Vec3(0.4, 0.0, 0.3)};
  const auto points = box_walls(box, kDp, 2, {3, false}, true);
  const auto normals = wall_normals(TankBoxSurface{box, true}, points, 2);
  ASSERT_EQ(normals.size(), points.size());
  int corner = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Vec3& p = points[i];
    const WallNormal& n = normals[i];
    EXPECT_NEAR(n.normal.norm(), 1.0, kPos);
    const Vec3 q = p + n.distance * n.normal;  // its surface point
    const bool left = p.x()<0.0, below = p.z() < 0.0, right = p.x()> 0.4;
    if ((left || right) && below) {  // behind a bottom corner: through the corner
      const Vec3 c(left ? 0.0 : 0.4, 0.0, 0.0);
      EXPECT_NEAR((q - c).norm(), 0.0, kPos) << p.transpose();
      if (std::abs(std::abs(p.x() - c.x()) - std::abs(p.z())) < kPos) {
        EXPECT_NEAR(std::abs(n.normal.x()), std::sqrt(0.5), kPos);  // the bisector
      }
      ++corner;
    } else {
      EXPECT_TRUE(at_layer_depth(n.distance, kDp, 3)) << p.transpose();
      const Vec3 face = left ? Vec3::UnitX() : right ? Vec3(-Vec3::UnitX()) : Vec3::UnitZ();
      EXPECT_NEAR((n.normal - face).norm(), 0.0, kPos) << p.transpose();
    }
  }
  EXPECT_EQ(corner, 2 * 9);  // two 3 x 3 corner regions
}

// Normals of a solid box point out of it (to the fluid), from the nearest face.
TEST(WallNormals, SolidBoxPointsOutwards) {
  const Box box{Vec3(0.2, 0.0, 0.0), Vec3(0.6, 0.0, 0.3)};
  const auto points = solid_box_walls({box}, kDp, 2, {2, false});
  const auto normals = wall_normals(SolidBoxSurface{{box}}, points, 2);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Vec3 g = points[i] + 2.0 * normals[i].distance * normals[i].normal;  // the ghost
    EXPECT_FALSE(inside(SolidBox{box}, g, 2)) << points[i].transpose();
    EXPECT_NEAR(normals[i].distance, depth_in(box, points[i], 2), kPos);
  }
}

// A solid cylinder's side particles get the radial normal, its cap particles the axial one.
TEST(WallNormals, SolidCylinderRadialAndAxial) {
  const SolidCylinder c{{Vec3(0.0, 0.0, 0.0), 0.25, 0.4}, true, false};
  const auto points = solid_cylinder_walls(c, kDp, 3, {2, false});
  const auto normals = wall_normals(SolidCylinderSurface{c}, points, 3);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Vec3& p = points[i];
    const double r = std::hypot(p.x(), p.y());
    const double to_side = c.cylinder.radius - r, to_top = c.cylinder.height - p.z();
    EXPECT_NEAR(normals[i].distance, std::min(to_side, to_top), kPos) << p.transpose();
    if (to_top < to_side - kPos) {
      EXPECT_NEAR((normals[i].normal - Vec3::UnitZ()).norm(), 0.0, kPos);
    } else if (to_side < to_top - kPos) {
      EXPECT_NEAR((normals[i].normal - Vec3(p.x() / r, p.y() / r, 0.0)).norm(), 0.0, kPos);
    }
  }
}

TEST(WallNormals, PointOnTheSurfaceIsRefused) {
  const Box box{Vec3::Zero(), Vec3(0.4, 0.0, 0.3)};
  EXPECT_NE(message_of([&] {
              wall_normals(TankBoxSurface{box, true}, {Vec3(0.0, 0.0, 0.1)}, 2);
            }).find("lies on its wall's surface"),
            std::string::npos);
}
