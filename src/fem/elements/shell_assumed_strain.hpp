#pragma once
// Degenerated (Ahmad) 8- and 9-node shell with assumed covariant strains (Huang & Hinton 1986;
// membrane tying of MITC9, Bucalem & Bathe 1993), 6 DOF per node in global axes.
//
// Geometry   X(xi,eta,zeta) = sum_a N_a (x_a + zeta h/2 V_a)                        (theory §1)
// Motion     U(xi,eta,zeta) = sum_a N_a (u_a + zeta h/2 theta_a x V_a)               (§1)
// Strains    covariant e_ij = (g_i . U_,j + g_j . U_,i)/2, i,j in {xi, eta, zeta}    (§2)
// Membrane   e_11 from 2x3 points (+-1/sqrt3, {-sqrt.6, 0, sqrt.6}), linear x quadratic (8-node:
//            without the xi eta^2 term, absent from d/dxi of the serendipity space); e_22 from
//            3x2 likewise; e_12 from 2x2 (+-1/sqrt3); all taken in the element-centre basis g^c
//            before interpolation and mapped back with it (MITC9i transformation, Wisniewski &
//            Turska 2018): exact constant-strain patch tests on distorted (straight-sided) meshes
//            (§3, eq. 5a)
// Shear      e_13 = A(eta) + xi B(eta) tied at the two Gauss points of the edges eta = +-1 and
//            by its element moments (int e_13; 9-node also int xi e_13), e_23 likewise: the
//            rotated Raviart-Thomas (9-node) / BDFM (8-node) shear spaces of the MITC9 / MITC8
//            plate elements (Brezzi, Bathe & Fortin 1989). Edge values are shared by
//            neighbours, so no shear locking as t -> 0, on distorted meshes too    (§3, eq. 5b)
//            e_33 not used (plane stress).
// Lamina     local Cartesian strains eps_ab = (e_a.g^i)(e_b.g^j) e_ij, frame e3 = normal,
//            e1 = projection of global x (global z if x is within 0.1 deg of the normal) (§4)
// Drilling   theta . V produces no displacement; a penalty k_d (theta.e3 - curl_n u / 2)^2 with
//            k_d = drill_factor * G * h (Hughes & Brezzi 1989) keeps K regular and is exactly
//            zero for rigid-body rotations                                            (§5)
// Integration 3x3 in-plane Gauss points times the section's through-thickness points.
//
// Limitations: small strains and rotations (geometric nonlinearity is issue 4); the 8-node
// (serendipity) variant is exact in the bending patch test only on parallelogram meshes (its
// shape functions do not contain the quadratic field otherwise); thickness constant per element.
#include <Eigen/Core>
#include <array>
#include <vector>

#include "core/types.hpp"
#include "fem/materials/element_history.hpp"
#include "fem/materials/material.hpp"
#include "fem/shape_functions.hpp"

namespace seiche::fem {

using ShellMatrix = Eigen::Matrix<double, 54, 54>;
using ShellVector = Eigen::Matrix<double, 54, 1>;
using ShellB = Eigen::Matrix<double, 5, 54>;

// Through-thickness integration: points zeta_k in [-1, 1] with weights summing to 2, each with
// its own material (layered sections of issue 4 give each layer its material).
struct ShellSection {
  double thickness = 0.0;
  std::vector<double> zeta;
  std::vector<double> weight;
  double drill_factor = 1.0e-3;
  // Layered sections: the material of each point (same length as zeta); empty: every point has
  // the material passed to the element's functions.
  std::vector<const Material*> material;
  // false: plain displacement-based Ahmad element (locks; kept as the baseline of the locking
  // tests and for the patch-test comparison).
  bool assumed_strain = true;
};
// n-point Gauss-Legendre section (2 is exact for a linear elastic flat shell).
ShellSection gauss_section(double thickness, int points);

// Follower pressure: p on the mid-surface through the CURRENT node positions x (3x3 Gauss, the
// rule of pressure_load, which it equals on the reference geometry) and its load stiffness,
//   f_a = -side p int N_a (g1 x g2) dxi deta,  g1 = sum N_b,xi x_b,  g2 = sum N_b,eta x_b,
//   K_ab = d f_a / d x_b = -side p int N_a (N_b,eta [g1]x - N_b,xi [g2]x) dxi deta,
// on the translations of the 6-DOF layout (rotation rows and columns zero; theory eq. 15.11).
void shell_follower_pressure(int nodes, const std::array<Vec3, 9>& x, int side, double p,
                             ShellVector& f, ShellMatrix& K);

struct ShellNodes {
  int n = 9;  // 8 or 9
  std::array<Vec3, 9> x{};
  std::array<Vec3, 9> director{};  // unit normals V_a
};

// Local orthonormal frame of the lamina at an in-plane point.
struct ShellFrame {
  Mat3 e;  // columns e1, e2, e3
};

// Stress resultants and surface stresses at the element centre, in the centre's lamina frame.
struct ShellResultants {
  Eigen::Vector3d membrane;    // N11 N22 N12 [N/m]
  Eigen::Vector3d moment;      // M11 M22 M12 [N m/m]
  Eigen::Vector2d shear;       // Q1 Q2 [N/m]
  std::array<Vec5, 3> stress;  // at zeta = -1 (bottom), 0 (mid), +1 (top) [Pa]
};

class ShellAssumedStrain {
 public:
  using Matrix = ShellMatrix;  // element matrices, of which dofs() rows and columns are used
  using Vector = ShellVector;
  ShellAssumedStrain(const ShellNodes& nodes, const ShellSection& section);

  int dofs() const { return 6 * nodes_.n; }
  // K = sum w det J B^T D B + drilling penalty (theory eqs 8, 10); 6n x 6n top-left block used.
  void stiffness(const Material& material, ShellMatrix& K) const;
  // Internal force f = sum w det J B^T sigma(B u_e) + K_drill u_e and its consistent tangent
  // K = sum w det J B^T D_t B + K_drill at element displacements u_e (small strains). Material
  // point p = (3 i + j) nz + k (in-plane Gauss point i, j; section point k) keeps its history
  // at history.view(p); points() of them.
  void internal_force(const Material& material, const ShellVector& ue,
                      const ElementHistory& history, ShellVector& f, ShellMatrix& K) const;
  int points() const { return 9 * static_cast<int>(section_.zeta.size()); }
  // Consistent mass M = int rho N^T N dV (+ a small drilling inertia, theory eq. 11).
  void mass(double rho, ShellMatrix& M) const;
  // Nodal forces of a uniform pressure p acting on the side `side` (+1 top, -1 bottom) of the
  // mid-surface, pushing into the shell: f_a = -side p int N_a n dA.
  void pressure_load(int side, double p, ShellVector& f) const;
  // Nodal forces of a uniform traction q [Pa] (global axes) on the mid-surface, the same on
  // either side.
  void traction_load(int side, const Vec3& q, ShellVector& f) const;
  // Lamina strains [eps11 eps22 g12 g13 g23] at a point from element DOFs u_e.
  Vec5 strain(double xi, double eta, double zeta, const ShellVector& ue) const;
  // With a history (nonlinear analyses): the section points of the centre Gauss point (p = 4 nz
  // + k) from their committed history, and the surface stresses at the outermost and middle
  // points of the matrix material instead of zeta = -1, 0, 1 (rewrites their trial history with
  // the values it holds after a commit).
  ShellResultants resultants(const Material& material, const ShellVector& ue,
                             const ElementHistory& history = {}) const;
  ShellFrame frame(double xi, double eta) const;
  // Assumed-strain B in the lamina frame at (xi, eta, zeta).
  ShellB local_B(double xi, double eta, double zeta) const;
  // Mid-surface area.
  double area() const;

 private:
  struct TyingRow {
    std::array<Eigen::Matrix<double, 1, 54>, 3> c;  // row(zeta) = c0 + zeta c1 + zeta^2 c2
    Eigen::Matrix<double, 1, 54> at(double zeta) const {
      return c[0] + zeta * (c[1] + zeta * c[2]);
    }
  };
  TyingRow fit(double xi, double eta, int row) const;
  static TyingRow zeta_fit(const ShellB& Bm, const ShellB& B0, const ShellB& Bp, int row);
  void build_tying();
  ShellB assumed_covariant(double xi, double eta, double zeta) const;
  double membrane_weight(int i, int j, double x, double y) const;
  Eigen::Matrix<double, 1, 54> edge_tied_shear(int c, double x, double y, double zeta) const;
  void add_drilling(double k_d, ShellMatrix& K) const;
  double drilling_modulus(const Material& material) const;
  const Material& point_material(const Material& element, std::size_t k) const {
    return section_.material.empty() ? element : *section_.material[k];
  }
  template <class Visit>
  void for_each_point(Visit&& visit) const;
  Mat5 to_lamina(const Mat3& e, const Vec3 g[3]) const;

  ShellNodes nodes_;
  ShellSection section_;
  double thickness_;                            // [m], section_.thickness
  std::array<Vec3, 3> gc_;                      // mid-surface covariant basis at the element centre
  std::array<TyingRow, 6> tyA_;                 // e_11 at 2x3 points (centre basis)
  std::array<TyingRow, 6> tyB_;                 // e_22 at 3x2 points
  std::array<TyingRow, 4> tyC_;                 // e_12 at 2x2 points
  std::array<std::array<TyingRow, 2>, 4> tyE_;  // e_13 at (+-a, +-1), e_23 at (+-1, +-a)
  std::array<TyingRow, 2> tyM0_, tyM1_;         // e_13, e_23 moments int f, int x f dxi deta
};

}  // namespace seiche::fem
