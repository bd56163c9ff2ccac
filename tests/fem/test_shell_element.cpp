// Property tests of the assumed-strain shells (8- and 9-node): rigid-body modes, rank (no
// spurious zero-energy modes), patch tests on distorted meshes, strain reproduction.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include "fem/element_family.hpp"
#include "fem/elements/shell_assumed_strain.hpp"
#include "fem_test_util.hpp"

using namespace seiche;
using namespace seiche::fem;
using namespace seiche::fem::test;

namespace {

const LinearElastic steel{.E = 2.1e11, .nu = 0.3, .rho = 7850};

// One element on a cylinder (curved, with exact directors), slightly distorted.
ShellNodes curved_element(int n) {
  ShellNodes nd;
  nd.n = n;
  const double R = 2.0;
  for (int a = 0; a < n; ++a) {
    const auto q = quad_node(a);
    const double s = 0.5 * (q[0] + 1) + 0.07 * q[1] * (1 - q[0] * q[0]), t = 0.5 * (q[1] + 1);
    const double ang = 0.4 * s - 0.2;
    nd.x[a] = Vec3(R * std::sin(ang), 0.9 * t, R * std::cos(ang));
    nd.director[a] = Vec3(std::sin(ang), 0, std::cos(ang));
  }
  return nd;
}

// The six rigid-body modes: translations, and rotations u = w x x, theta = w.
std::vector<ShellVector> rigid_modes(const ShellNodes& nd) {
  std::vector<ShellVector> modes;
  for (int k = 0; k < 6; ++k) {
    ShellVector u = ShellVector::Zero();
    for (int a = 0; a < nd.n; ++a) {
      if (k < 3) {
        u[6 * a + k] = 1.0;
      } else {
        const Vec3 w = Vec3::Unit(k - 3);
        u.segment<3>(6 * a) = w.cross(nd.x[a]);
        u.segment<3>(6 * a + 3) = w;
      }
    }
    modes.push_back(u);
  }
  return modes;
}

}  // namespace

class ShellElement : public ::testing::TestWithParam<int> {};

// Rigid-body modes store no energy: u^T K u / (||K|| ||u||^2) at round-off level (1e-13 for a
// 54x54 matrix whose entries span E h and E h^3: about 100 eps times a modest condition factor).
TEST_P(ShellElement, RigidBodyModesHaveZeroEnergy) {
  const ShellNodes nd = curved_element(GetParam());
  ShellMatrix K;
  ShellAssumedStrain(nd, gauss_section(0.05, 2)).stiffness(steel, K);
  const int n = 6 * nd.n;
  const Eigen::MatrixXd Kd = K.topLeftCorner(n, n);
  for (const ShellVector& u : rigid_modes(nd)) {
    const Eigen::VectorXd v = u.head(n);
    EXPECT_LT(std::abs(v.dot(Kd * v)) / (Kd.norm() * v.squaredNorm()), 1e-13);
  }
}

// Exactly 6 zero eigenvalues: no spurious (hourglass) modes. Gap criterion: the 7th eigenvalue
// exceeds 1e-9 of the largest, the 6th is below 1e-12 of it (round-off).
TEST_P(ShellElement, ExactlySixZeroEnergyModes) {
  for (double h : {0.05, 0.002}) {
    const ShellNodes nd = curved_element(GetParam());
    ShellMatrix K;
    ShellAssumedStrain(nd, gauss_section(h, 2)).stiffness(steel, K);
    const int n = 6 * nd.n;
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(K.topLeftCorner(n, n));
    const Eigen::VectorXd ev = es.eigenvalues();
    const double top = ev[n - 1];
    EXPECT_LT(std::abs(ev[5]) / top, 1e-12) << "h=" << h;
    EXPECT_GT(ev[6] / top, 1e-9) << "h=" << h << " spurious mode";
  }
}

// Symmetric stiffness and mass; mass of a flat element = rho h A on each translation.
TEST_P(ShellElement, SymmetricAndMassConserving) {
  const ShellNodes nd = curved_element(GetParam());
  const ShellAssumedStrain el(nd, gauss_section(0.05, 2));
  ShellMatrix K, M;
  el.stiffness(steel, K);
  el.mass(7850, M);
  EXPECT_LT((K - K.transpose()).norm(), 1e-12 * K.norm());
  EXPECT_LT((M - M.transpose()).norm(), 1e-12 * M.norm());
  ShellVector ux = ShellVector::Zero();
  for (int a = 0; a < nd.n; ++a) ux[6 * a] = 1.0;
  // Total mass = rho * volume = rho h A up to the interpolation error of the unit directors
  // (quadratic interpolation over 0.4 rad shortens them by ~(0.2)^4/8 = 2e-4): 1e-3 relative.
  EXPECT_NEAR(ux.dot(M * ux), 7850 * 0.05 * el.area(), 1e-3 * 7850 * 0.05 * el.area());
}

INSTANTIATE_TEST_SUITE_P(Fem, ShellElement, ::testing::Values(8, 9));

namespace {

// 2x2 patch on [0,1]^2. 9-node: piecewise-bilinear map with the centre moved (general
// straight-sided quads); 8-node: an affine (parallelogram) map — serendipity elements are not
// exact for quadratic fields on non-parallelogram shapes (ZTZ vol. 1 §6.4.3).
Model patch_model(ElementKind kind, bool assumed = true, bool bilinear = false) {
  Model m = model_with(1.0e6, 0.25);
  m.options.assumed_strain = assumed;
  PatchSpec p = rectangle_patch(1.0, 1.0);
  p.nx = p.ny = 2;
  p.kind = kind;
  p.thickness = 0.02;
  if (kind == ElementKind::shell9 || bilinear) {
    const Vec3 c(0.57, 0.41, 0.0);
    p.map = [c](double s, double t) {
      const double u = s < 0.5 ? s / 0.5 : (s - 0.5) / 0.5, v = t < 0.5 ? t / 0.5 : (t - 0.5) / 0.5;
      const double x0 = s < 0.5 ? 0.0 : 0.5, x1 = s < 0.5 ? 0.5 : 1.0;
      const double y0 = t < 0.5 ? 0.0 : 0.5, y1 = t < 0.5 ? 0.5 : 1.0;
      auto corner = [&](double x, double y) {
        return (x == 0.5 && y == 0.5) ? c : Vec3(x, y, 0.0);
      };
      return Vec3((1 - u) * (1 - v) * corner(x0, y0) + u * (1 - v) * corner(x1, y0) +
                  u * v * corner(x1, y1) + (1 - u) * v * corner(x0, y1));
    };
  } else {
    p.map = [](double s, double t) { return Vec3(s + 0.3 * t, 0.2 * s + 0.9 * t, 0.0); };
  }
  add_patch(m.mesh, p);
  return m;
}

using Field = std::function<std::array<double, 6>(const Vec3&)>;

// Prescribes `exact` on the boundary nodes, solves, and returns the largest error at the
// interior nodes relative to the largest value of the field.
double patch_error(ElementKind kind, const Field& exact, bool assumed = true) {
  Model m = patch_model(kind, assumed);
  std::vector<char> on_edge(m.mesh.nodes(), 0);
  for (const char* set : {"xmin", "xmax", "ymin", "ymax"}) {
    for (int n : m.mesh.node_sets[set]) on_edge[n] = 1;
  }
  for (int n = 0; n < m.mesh.nodes(); ++n) {
    if (!on_edge[n]) continue;
    Support s;
    s.nodes = {n};
    s.dofs = support_mask("fixed");
    const auto v = exact(m.mesh.x[n]);
    std::copy(v.begin(), v.end(), s.value.begin());
    m.supports.push_back(s);
  }
  const Solved sol = solve(m);
  double err = 0, scale = 0;
  for (int n = 0; n < m.mesh.nodes(); ++n) {
    const auto v = exact(m.mesh.x[n]);
    for (int d = 0; d < 6; ++d) {
      scale = std::max(scale, std::abs(v[d]));
      if (!on_edge[n]) err = std::max(err, std::abs(sol.at(n, d) - v[d]));
    }
  }
  return err / scale;
}

}  // namespace

class ShellPatch : public ::testing::TestWithParam<ElementKind> {};

// Membrane patch: u = (a x + b y, c x + d y, 0), drilling theta_z = (c - b)/2 (the rotation of
// the field). Exact to round-off: 1e-10 relative (condition number of K ~ 1e5 for h/L = 0.02).
TEST_P(ShellPatch, MembraneConstantStrainIsExact) {
  const double err = patch_error(GetParam(), [](const Vec3& x) {
    return std::array<double, 6>{1e-3 * x.x() + 4e-4 * x.y(), -2e-4 * x.x() + 7e-4 * x.y(), 0, 0, 0,
                                 0.5 * (-2e-4 - 4e-4)};
  });
  EXPECT_LT(err, 1e-10);
}

// Bending patch: w = (kx x^2 + ky y^2 + kxy x y)/2, theta_x = w_y, theta_y = -w_x (zero
// transverse shear, constant moments). Exact to round-off (1e-9: K's condition ~1e8 here).
TEST_P(ShellPatch, BendingConstantCurvatureIsExact) {
  const double kx = 2e-3, ky = -1e-3, kxy = 1.5e-3;
  const double err = patch_error(GetParam(), [=](const Vec3& x) {
    const double w = 0.5 * (kx * x.x() * x.x() + ky * x.y() * x.y() + kxy * x.x() * x.y());
    const double wx = kx * x.x() + 0.5 * kxy * x.y(), wy = ky * x.y() + 0.5 * kxy * x.x();
    return std::array<double, 6>{0, 0, w, wy, -wx, 0};
  });
  EXPECT_LT(err, 1e-9);
}

INSTANTIATE_TEST_SUITE_P(Fem, ShellPatch,
                         ::testing::Values(ElementKind::shell8, ElementKind::shell9));

// Transverse-shear reproduction: w = g x + k y, theta = 0 gives gamma_13 = g, gamma_23 = k
// (lamina frame = global x, y here) and no other strain, at every point of a distorted
// (straight-sided, non-parallelogram) element, 8-node too: the covariant shears g . g_1, g . g_2
// are linear in eta, xi there, inside the edge-tied shear spaces.
TEST(ShellElementStrain, ConstantTransverseShearIsReproduced) {
  for (int n : {8, 9}) {
    Model m = patch_model(n == 9 ? ElementKind::shell9 : ElementKind::shell8, true, true);
    compute_directors(m.mesh);
    const ShellAssumedStrain el = make_shell(m, 0);
    ShellVector u = ShellVector::Zero();
    const auto nodes = m.mesh.element_nodes(0);
    for (int a = 0; a < n; ++a) u[6 * a + 2] = 2e-3 * m.mesh.x[nodes[a]].x() - 1e-3 * m.mesh.x[nodes[a]].y();
    for (double xi : {-0.8, 0.1, 0.6}) {
      for (double zeta : {-1.0, 0.3}) {
        const Vec5 e = el.strain(xi, 0.35 * xi - 0.2, zeta, u);
        EXPECT_NEAR(e[3], 2e-3, 1e-15);
        EXPECT_NEAR(e[4], -1e-3, 1e-15);
        EXPECT_NEAR(e.head<3>().norm(), 0.0, 1e-15);
      }
    }
  }
}

