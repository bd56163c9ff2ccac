// Face quadrature (fem/face_quadrature.hpp): what the coupling's pressure transfer and the
// hydrostatic load integrate with.
//
// References: the exact areas of the faces of a cylindrical shell (R +- h/2) angle L and of a
// brick; the statics of a point force (total force and moment reproduced exactly: the mapping is
// conservative); the element's own uniform-pressure load vector (ShellAssumedStrain::
// pressure_load, HexSolid::pressure_load) on a flat shell and a brick face.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include "fem/corotational.hpp"
#include "fem/element_kernels.hpp"
#include "fem/face_quadrature.hpp"
#include "fem/surface.hpp"
#include "fem_test_util.hpp"

using namespace seiche;
using namespace seiche::fem;
using namespace seiche::fem::test;

namespace {

double face_area(const Model& m, const std::vector<Face>& faces, int order) {
  double area = 0.0;
  for (const Face& f : faces) {
    for (const FacePoint& p : face_points(m, f, order)) area += p.area;
  }
  return area;
}

// A quarter cylinder R = 2, h = 0.1, 1 m long, on 4 x 2 nine-node shells.
Model cylinder() {
  Model m = model_with(1e9, 0.3);
  PatchSpec p = cylinder_patch(Vec3(0, 0, 0), 2.0, 0.0, std::numbers::pi / 2, 1.0);
  p.nx = 4;
  p.ny = 2;
  p.thickness = 0.1;
  add_patch(m.mesh, p);
  compute_directors(m.mesh);
  return m;
}

}  // namespace

// The top and bottom faces of a curved shell: (R +- h/2) pi/2 L, not the mid-surface's R pi/2 L
// (differs by 2.5%). Tolerance 1e-4 relative: the quadratic interpolation of a 22.5-degree arc
// per element is not a circle (its length differs by about 1e-5).
TEST(FaceQuadrature, ShellFacesHaveTheAreaOfTheFaceNotOfTheMidSurface) {
  const Model m = cylinder();
  const double R = 2.0, h = 0.1, arc = std::numbers::pi / 2;
  const bool outward = m.mesh.director[0].dot(Vec3(m.mesh.x[0].x(), 0, m.mesh.x[0].z())) > 0;
  const double top = (R + (outward ? 0.5 : -0.5) * h) * arc;
  const double bottom = (R - (outward ? 0.5 : -0.5) * h) * arc;
  EXPECT_NEAR(face_area(m, m.mesh.face_sets.at("top"), 5), top, 1e-4 * top);
  EXPECT_NEAR(face_area(m, m.mesh.face_sets.at("bottom"), 5), bottom, 1e-4 * bottom);
  // The top face's normal is along the director, the bottom's against it (the geometric normal of
  // the quadratic face and the interpolated exact directors differ by ~3e-4 rad: 1e-6 in cos).
  const Face f{0, 1};
  for (const FacePoint& p : face_points(m, f)) {
    const SurfacePoint s =
        element_point(m, number_dofs(m), 0, p.natural, Eigen::VectorXd::Zero(number_dofs(m).total),
                      Eigen::VectorXd::Zero(number_dofs(m).total));
    EXPECT_NEAR(face_normal(m, f, p.natural).dot(s.normal), 1.0, 1e-6);
    EXPECT_NEAR(face_normal(m, Face{0, -1}, p.natural).dot(s.normal), -1.0, 1e-6);
  }
}

// Brick faces: unit areas, unit normals out of the brick along the axes (exact for a box).
TEST(FaceQuadrature, BrickFacesPointOutOfTheBrick) {
  Model m = model_with(1e9, 0.3);
  add_brick_box(m.mesh, Vec3(0, 0, 0), Vec3(1, 2, 3), {1, 1, 1}, ElementKind::hex27, 0);
  for (int f = 0; f < 6; ++f) {
    const int d = f / 2;
    Vec3 expected = Vec3::Zero();
    expected[d] = f % 2 == 0 ? -1.0 : 1.0;
    const double area = 6.0 / (d == 0 ? 1.0 : d == 1 ? 2.0 : 3.0);
    EXPECT_NEAR(face_area(m, {Face{0, f}}, 3), area, 1e-12 * area) << "face " << f;
    for (const FacePoint& p : face_points(m, Face{0, f})) {
      EXPECT_NEAR(std::abs(p.natural[d]), 1.0, 0.0);
      EXPECT_LT((face_normal(m, Face{0, f}, p.natural) - expected).norm(), 1e-14) << f;
    }
  }
}

// A force at any element point, shell (at zeta = 0.7 and at 3, outside the thickness: the
// coupling's particle layers) or brick: the nodal loads sum to F and their moment about the origin
// is x_p x F (exact up to rounding, 1e-12 relative).
TEST(FaceQuadrature, PointForceKeepsTotalForceAndMoment) {
  Model m = cylinder();
  add_brick_box(m.mesh, Vec3(0, 0, -3), Vec3(1, 1, -2), {1, 1, 1}, ElementKind::hex20, 0);
  const DofMap dofs = number_dofs(m);
  const Vec3 F(3.0, -1.0, 2.0), theta(1.2, -0.7, 0.9);
  // On the reference geometry, and turned by a finite rigid rotation R = exp(theta) (u =
  // (R - I) X, theta on the rotations): the moment about the origin is x_p(u) x F either way.
  const Mat3 R = rotation_exp(theta);
  Eigen::VectorXd turned = Eigen::VectorXd::Zero(dofs.total);
  for (int n = 0; n < m.mesh.nodes(); ++n) {
    if (dofs.count[n] == 0) continue;
    turned.segment<3>(dofs.first[n]) = (R - Mat3::Identity()) * m.mesh.x[n];
    if (dofs.count[n] == 6) turned.segment<3>(dofs.first[n] + 3) = theta;
  }
  for (const Eigen::VectorXd& u : {Eigen::VectorXd(Eigen::VectorXd::Zero(dofs.total)), turned}) {
    for (int e = 0; e < m.mesh.elements(); ++e) {
      const bool shell = element_traits(m.mesh.kind[e]).mid_surface;
      for (const double zeta : shell ? std::vector<double>{0.7, 3.0} : std::vector<double>{1.0}) {
        const Vec3 q(0.3, -0.6, zeta);
        Eigen::VectorXd f = Eigen::VectorXd::Zero(dofs.total);
        const std::vector<Vec3> directors = current_directors(m, dofs, u);
        add_point_force(m, dofs, e, q, F, f, &directors);
        Vec3 force = Vec3::Zero(), moment = Vec3::Zero();
        for (int n = 0; n < m.mesh.nodes(); ++n) {
          if (dofs.count[n] == 0) continue;
          const Vec3 fn = f.segment<3>(dofs.first[n]);
          force += fn;
          moment += Vec3(m.mesh.x[n] + u.segment<3>(dofs.first[n])).cross(fn);
          if (dofs.count[n] == 6) moment += f.segment<3>(dofs.first[n] + 3);
        }
        const Vec3 xp = element_point(m, dofs, e, q, u, u).x;
        EXPECT_LT((force - F).norm(), 1e-12 * F.norm()) << e;
        EXPECT_LT((moment - xp.cross(F)).norm(), 1e-12 * (xp.norm() + 1) * F.norm()) << e;
      }
    }
  }
}

// A uniform pressure p integrated point by point (f = -sum p n A at the face points) equals the
// element's own pressure load vector on a flat shell (either side) and on a brick face (1e-12).
TEST(FaceQuadrature, UniformPressureEqualsTheElementsPressureLoad) {
  Model m = model_with(1e9, 0.3);
  PatchSpec p = rectangle_patch(2.0, 1.0, 0.3);
  p.nx = p.ny = 1;
  add_patch(m.mesh, p);
  add_brick_box(m.mesh, Vec3(0, 0, -3), Vec3(1, 1, -2), {1, 1, 1}, ElementKind::hex27, 0);
  compute_directors(m.mesh);
  const DofMap dofs = number_dofs(m);
  const double pressure = 1234.0;
  for (const Face face : {Face{0, 1}, Face{0, -1}, Face{1, 3}, Face{1, 4}}) {
    Eigen::VectorXd by_points = Eigen::VectorXd::Zero(dofs.total);
    for (const FacePoint& q : face_points(m, face)) {
      add_point_force(m, dofs, face.element, q.natural,
                      -pressure * q.area * face_normal(m, face, q.natural), by_points);
    }
    ElementVector fe;
    element_pressure(m, face, pressure, fe);
    Eigen::VectorXd by_element = Eigen::VectorXd::Zero(dofs.total);
    const auto nodes = m.mesh.element_nodes(face.element);
    const int dpn = dofs.count[nodes[0]];
    for (std::size_t k = 0; k < nodes.size(); ++k) {
      by_element.segment(dofs.first[nodes[k]], dpn) += fe.segment(dpn * static_cast<int>(k), dpn);
    }
    EXPECT_LT((by_points - by_element).norm(), 1e-12 * by_element.norm())
        << "element " << face.element << " side " << face.side;
  }
}

// A rectangle in the yz plane (a vertical plate facing x, as the coupled dam-break plate): the
// top face's normal is +x, the edge sets are named after y and z (exact).
TEST(FaceQuadrature, RectangleInTheYzPlaneFacesX) {
  Model m = model_with(1e9, 0.3);
  PatchSpec p = rectangle_patch(1.2, 1.5, 0.0, RectanglePlane::yz);
  p.nx = 2;
  p.ny = 3;
  add_patch(m.mesh, p);
  compute_directors(m.mesh);
  for (const char* set : {"ymin", "ymax", "zmin", "zmax"}) EXPECT_TRUE(m.mesh.node_sets.count(set));
  EXPECT_NEAR(face_area(m, m.mesh.face_sets.at("top"), 3), 1.2 * 1.5, 1e-12);
  for (const FacePoint& q : face_points(m, Face{0, 1})) {
    EXPECT_LT((face_normal(m, Face{0, 1}, q.natural) - Vec3::UnitX()).norm(), 1e-14);
  }
  for (const int n : m.mesh.node_sets.at("zmax")) EXPECT_NEAR(m.mesh.x[n].z(), 1.5, 1e-14);
}
