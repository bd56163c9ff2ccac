#include "fem/elements/shell_assumed_strain.hpp"

#include <Eigen/Dense>
#include <cmath>

#include "core/error.hpp"

namespace seiche::fem {

namespace {

const double ta = 1.0 / std::sqrt(3.0);  // 2-point Gauss abscissa
const double tb = std::sqrt(0.6);        // 3-point Gauss abscissa
const double tyA_xi[2] = {-ta, ta};
const double tyA_eta[3] = {-tb, 0.0, tb};

// Linear Lagrange through -+ta and quadratic Lagrange through -tb, 0, tb.
double lin(int i, double x) {
  return i == 0 ? (ta - x) / (2 * ta) : (ta + x) / (2 * ta);
}
double quad(int j, double x) {
  if (j == 0) return x * (x - tb) / (2 * tb * tb);
  if (j == 1) return 1.0 - x * x / (tb * tb);
  return x * (x + tb) / (2 * tb * tb);
}

// Covariant base vectors g_i = dX/dxi_i at a point (theory eq. 2).
void base_vectors(const ShellNodes& nd, double h, const Shape2& s, double zeta, Vec3 g[3]) {
  g[0].setZero();
  g[1].setZero();
  g[2].setZero();
  for (int a = 0; a < nd.n; ++a) {
    const Vec3 p = nd.x[a] + 0.5 * zeta * h * nd.director[a];
    g[0] += s.dxi[a] * p;
    g[1] += s.deta[a] * p;
    g[2] += 0.5 * h * s.N[a] * nd.director[a];
  }
}

// Rows e_11 e_22 e_12 e_13 e_23 of the covariant strain-displacement matrix (theory eq. 4).
ShellB covariant_B(const ShellNodes& nd, double h, double xi, double eta, double zeta) {
  const Shape2 s = quad_shape(nd.n, xi, eta);
  Vec3 g[3];
  base_vectors(nd, h, s, zeta, g);
  constexpr int I[5] = {0, 1, 0, 0, 1}, J[5] = {0, 1, 1, 2, 2};
  ShellB B = ShellB::Zero();
  for (int a = 0; a < nd.n; ++a) {
    const double t[3] = {s.dxi[a], s.deta[a], 0.0};
    const double r[3] = {0.5 * h * zeta * s.dxi[a], 0.5 * h * zeta * s.deta[a], 0.5 * h * s.N[a]};
    const Vec3 vg[3] = {nd.director[a].cross(g[0]), nd.director[a].cross(g[1]),
                        nd.director[a].cross(g[2])};
    for (int c = 0; c < 5; ++c) {
      const int i = I[c], j = J[c];
      B.block<1, 3>(c, 6 * a) = (0.5 * (t[j] * g[i] + t[i] * g[j])).transpose();
      B.block<1, 3>(c, 6 * a + 3) = (0.5 * (r[j] * vg[i] + r[i] * vg[j])).transpose();
    }
  }
  return B;
}

// Abaqus' default shell frame: e1 = projection of global x, or of global z when x is within
// 0.1 degree of the normal.
Mat3 lamina_frame(const Vec3& normal) {
  Mat3 e;
  const Vec3 n = normal.normalized();
  Vec3 ref = Vec3::UnitX();
  if (std::abs(n.dot(ref)) > std::cos(0.1 * M_PI / 180.0)) ref = Vec3::UnitZ();
  const Vec3 e1 = (ref - ref.dot(n) * n).normalized();
  e.col(0) = e1;
  e.col(1) = n.cross(e1);
  e.col(2) = n;
  return e;
}

// Change of basis of strain-tensor components [11 22 12 13 23]: target components
// eps'_kl = t_ki t_lj eps_ij with t(k, i) = a_k . g^i; e_33 omitted (plane stress). With
// `engineering`, off-diagonal targets are doubled (gamma = 2 eps) (theory eq. 7).
Mat5 tensor_transform(const Mat3& t, bool engineering) {
  constexpr int A[5] = {0, 1, 0, 0, 1}, B[5] = {0, 1, 1, 2, 2};
  Mat5 T;
  for (int l = 0; l < 5; ++l) {
    const int a = A[l], b = B[l];
    const double f = (engineering && a != b) ? 2.0 : 1.0;
    for (int c = 0; c < 5; ++c) {
      const int i = A[c], j = B[c];
      T(l, c) = f * (i == j ? t(a, i) * t(b, i) : t(a, i) * t(b, j) + t(a, j) * t(b, i));
    }
  }
  return T;
}

// Rows of the contravariant base vectors g^i of the basis g_i.
Mat3 contravariant(const Vec3 g[3]) {
  Mat3 Jm;
  Jm << g[0], g[1], g[2];
  return Jm.inverse();
}

// Covariant (basis g) -> lamina engineering strains in the frame e (columns).
Mat5 covariant_to_local(const Mat3& e, const Vec3 g[3]) {
  return tensor_transform(e.transpose() * contravariant(g).transpose(), true);
}

}  // namespace

ShellSection gauss_section(double thickness, int points) {
  const GaussRule r = gauss_legendre(points);
  ShellSection s;
  s.thickness = thickness;
  s.zeta.assign(r.x.begin(), r.x.begin() + r.n);
  s.weight.assign(r.w.begin(), r.w.begin() + r.n);
  return s;
}

ShellAssumedStrain::ShellAssumedStrain(const ShellNodes& nodes, const ShellSection& section)
    : nodes_(nodes), section_(section), thickness_(section.thickness) {
  base_vectors(nodes_, thickness_, quad_shape(nodes_.n, 0.0, 0.0), 0.0, gc_.data());
  build_tying();
}

// Tying rows at zeta = -1, 0, 1 fitted exactly by a quadratic in zeta (theory eq. 6). Membrane
// rows (e_11, e_22, e_12) are expressed in the element-centre basis g^c (MITC9i transformation of
// Wisniewski & Turska 2018; theory eq. 6a); transverse-shear rows stay covariant (theory eq. 5b).
ShellAssumedStrain::TyingRow ShellAssumedStrain::fit(double xi, double eta, int row) const {
  Mat5 T = Mat5::Identity();
  if (row < 3) {
    Mat3 Gc;
    Gc << gc_[0], gc_[1], gc_[2];
    Vec3 g[3];
    base_vectors(nodes_, thickness_, quad_shape(nodes_.n, xi, eta), 0.0, g);
    T = tensor_transform(Gc.transpose() * contravariant(g).transpose(), false);
  }
  const ShellB Bm = T * covariant_B(nodes_, thickness_, xi, eta, -1.0);
  const ShellB B0 = T * covariant_B(nodes_, thickness_, xi, eta, 0.0);
  const ShellB Bp = T * covariant_B(nodes_, thickness_, xi, eta, 1.0);
  return zeta_fit(Bm, B0, Bp, row);
}

// row(zeta) = c0 + zeta c1 + zeta^2 c2 through the values at zeta = -1, 0, 1 (theory eq. 6).
ShellAssumedStrain::TyingRow ShellAssumedStrain::zeta_fit(const ShellB& Bm, const ShellB& B0,
                                                          const ShellB& Bp, int row) {
  TyingRow r;
  r.c[0] = B0.row(row);
  r.c[1] = 0.5 * (Bp.row(row) - Bm.row(row));
  r.c[2] = 0.5 * (Bp.row(row) + Bm.row(row)) - B0.row(row);
  return r;
}

// Membrane tying at the 2x3 / 3x2 / 2x2 points (theory eq. 5a); transverse shear at the two
// Gauss points of each edge plus its element moments int f and int x f (theory eq. 5b).
void ShellAssumedStrain::build_tying() {
  for (int i = 0; i < 2; ++i) {
    for (int j = 0; j < 3; ++j) {
      tyA_[3 * i + j] = fit(tyA_xi[i], tyA_eta[j], 0);
      tyB_[3 * i + j] = fit(tyA_eta[j], tyA_xi[i], 1);
    }
    for (int j = 0; j < 2; ++j) {
      tyC_[2 * i + j] = fit(tyA_xi[i], tyA_xi[j], 2);
      const double edge = j == 0 ? -1.0 : 1.0;
      tyE_[2 * i + j] = {fit(tyA_xi[i], edge, 3), fit(edge, tyA_xi[i], 4)};
    }
  }
  // Moments by the 3x3 rule: exact for the polynomial covariant shears of straight-sided elements.
  const GaussRule r = gauss_legendre(3);
  for (auto* m : {&tyM0_, &tyM1_}) {
    for (TyingRow& row : *m) {
      for (auto& c : row.c) c.setZero();
    }
  }
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      const double w = r.w[i] * r.w[j];
      const ShellB Bm = covariant_B(nodes_, thickness_, r.x[i], r.x[j], -1.0);
      const ShellB B0 = covariant_B(nodes_, thickness_, r.x[i], r.x[j], 0.0);
      const ShellB Bp = covariant_B(nodes_, thickness_, r.x[i], r.x[j], 1.0);
      const TyingRow r13 = zeta_fit(Bm, B0, Bp, 3), r23 = zeta_fit(Bm, B0, Bp, 4);
      for (int k = 0; k < 3; ++k) {
        tyM0_[0].c[k] += w * r13.c[k];
        tyM1_[0].c[k] += w * r.x[i] * r13.c[k];
        tyM0_[1].c[k] += w * r23.c[k];
        tyM1_[1].c[k] += w * r.x[j] * r23.c[k];
      }
    }
  }
}

// Weight of the tying point (x_i, y_j) (x_i = +-a, y_j in {-b, 0, b}) in e_11 = A(y) + x B(y) at
// (x, y) (theory eq. 5a). 9-node: A, B quadratic (linear x quadratic Lagrange). 8-node: B linear
// through y = +-b (span{1, x, y, xy, y^2} = d/dx of the serendipity space).
double ShellAssumedStrain::membrane_weight(int i, int j, double x, double y) const {
  if (nodes_.n == 9) return lin(i, x) * quad(j, y);
  const double b_lin = j == 1 ? 0.0 : (j == 0 ? tb - y : tb + y) / (2 * tb);
  return 0.5 * quad(j, y) + (lin(i, x) - 0.5) * b_lin;
}

// Assumed covariant strains: tying values interpolated in (xi, eta) (theory eq. 5).
ShellB ShellAssumedStrain::assumed_covariant(double xi, double eta, double zeta) const {
  if (!section_.assumed_strain) return covariant_B(nodes_, thickness_, xi, eta, zeta);
  ShellB B = ShellB::Zero();
  for (int i = 0; i < 2; ++i) {
    for (int j = 0; j < 3; ++j) {
      B.row(0) += membrane_weight(i, j, xi, eta) * tyA_[3 * i + j].at(zeta);
      B.row(1) += membrane_weight(i, j, eta, xi) * tyB_[3 * i + j].at(zeta);
    }
    for (int j = 0; j < 2; ++j) B.row(2) += lin(i, xi) * lin(j, eta) * tyC_[2 * i + j].at(zeta);
  }
  B.row(3) = edge_tied_shear(0, xi, eta, zeta);
  B.row(4) = edge_tied_shear(1, eta, xi, zeta);
  return B;
}

// Edge-tied transverse shear, component c (0: e_13 with x = xi, y = eta; 1: e_23 with x = eta,
// y = xi), f = A(y) + x B(y) (theory eq. 5b): A(+-1), B(+-1) from the edge points (+-a, +-1);
// A(0) from int f = 2 int A dy (Simpson, exact for quadratic A) and, 9-node, B(0) from
// int x f = 2/3 int B dy; 8-node: B linear (rotated BDFM space, Brezzi, Bathe & Fortin 1989).
Eigen::Matrix<double, 1, 54> ShellAssumedStrain::edge_tied_shear(int c, double x, double y,
                                                                 double zeta) const {
  Eigen::Matrix<double, 1, 54> row = Eigen::Matrix<double, 1, 54>::Zero();
  const double bubble = 1.0 - y * y;
  const bool serendipity = nodes_.n == 8;
  for (int i = 0; i < 2; ++i) {
    for (int j = 0; j < 2; ++j) {
      const double s = j == 0 ? -1.0 : 1.0, Ls = 0.5 * y * (y + s);
      const double w = serendipity ? 0.5 * Ls - bubble / 8 + (lin(i, x) - 0.5) * 0.5 * (1 + s * y)
                                   : lin(i, x) * (Ls - bubble / 4);
      row += w * tyE_[2 * i + j][c].at(zeta);
    }
  }
  row += bubble * 3.0 / 8.0 * tyM0_[c].at(zeta);
  if (!serendipity) row += bubble * 9.0 / 8.0 * x * tyM1_[c].at(zeta);
  return row;
}

ShellFrame ShellAssumedStrain::frame(double xi, double eta) const {
  const Shape2 s = quad_shape(nodes_.n, xi, eta);
  Vec3 g[3];
  base_vectors(nodes_, thickness_, s, 0.0, g);
  return {lamina_frame(g[0].cross(g[1]))};
}

ShellB ShellAssumedStrain::local_B(double xi, double eta, double zeta) const {
  const Shape2 s = quad_shape(nodes_.n, xi, eta);
  Vec3 g0[3], g[3];
  base_vectors(nodes_, thickness_, s, 0.0, g0);
  base_vectors(nodes_, thickness_, s, zeta, g);
  return to_lamina(lamina_frame(g0[0].cross(g0[1])), g) * assumed_covariant(xi, eta, zeta);
}

// Assumed membrane strains are components in the centre basis, transverse shears (and the plain
// element's strains) covariant in the point's basis (theory eq. 7).
Mat5 ShellAssumedStrain::to_lamina(const Mat3& e, const Vec3 g[3]) const {
  Mat5 T = covariant_to_local(e, g);
  if (section_.assumed_strain) T.leftCols<3>() = covariant_to_local(e, gc_.data()).leftCols<3>();
  return T;
}

// Calls visit(p, B, w) at every material point: B the assumed-strain operator in the lamina frame,
// w = w_i w_j w_k det J its integration weight, p = (3 i + j) nz + k.
template <class Visit>
void ShellAssumedStrain::for_each_point(Visit&& visit) const {
  const GaussRule r = gauss_legendre(3);
  const int nz = static_cast<int>(section_.zeta.size());
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      const Shape2 s = quad_shape(nodes_.n, r.x[i], r.x[j]);
      Vec3 g0[3];
      base_vectors(nodes_, thickness_, s, 0.0, g0);
      const Mat3 e = lamina_frame(g0[0].cross(g0[1]));
      for (int k = 0; k < nz; ++k) {
        Vec3 g[3];
        base_vectors(nodes_, thickness_, s, section_.zeta[k], g);
        const double detJ = g[0].cross(g[1]).dot(g[2]);
        if (!(detJ > 0.0))
          throw core::NumericalError(
              "shell element with det J <= 0 (inverted or "
              "degenerate geometry / director)");
        const ShellB B = to_lamina(e, g) * assumed_covariant(r.x[i], r.x[j], section_.zeta[k]);
        visit((3 * i + j) * nz + k, B, r.w[i] * r.w[j] * section_.weight[k] * detJ);
      }
    }
  }
}

// Drilling stiffness k_d = drill_factor G h with G the section's mean elastic shear modulus.
double ShellAssumedStrain::drilling_modulus(const Material& material) const {
  double G = 0.0, w = 0.0;
  for (std::size_t k = 0; k < section_.zeta.size(); ++k) {
    Vec5 stress;
    Mat5 D;
    lamina_update(point_material(material, k), Vec5::Zero(), {}, stress, D);
    G += section_.weight[k] * D(2, 2);
    w += section_.weight[k];
  }
  return section_.drill_factor * G / w * thickness_;
}

// K = sum_g sum_k w_g w_k det J B^T D B (theory eq. 8).
void ShellAssumedStrain::stiffness(const Material& material, ShellMatrix& K) const {
  K.setZero();
  // B^T D B = (L^T B)^T (L^T B) with D = L L^T: a symmetric rank-5 update of the lower triangle
  // (half the flops of the dense product); the upper triangle is filled at the end.
  const int nz = static_cast<int>(section_.zeta.size());
  std::vector<Mat5> Lt(section_.zeta.size());
  for (int k = 0; k < nz; ++k) {
    Vec5 stress;
    Mat5 D;
    lamina_update(point_material(material, k), Vec5::Zero(), {}, stress, D);
    Lt[k] = Eigen::LLT<Mat5>(D).matrixU();
  }
  for_each_point([&](int p, const ShellB& B, double w) {
    const ShellB C = Lt[p % nz] * B;
    K.selfadjointView<Eigen::Lower>().rankUpdate(C.transpose(), w);
  });
  add_drilling(drilling_modulus(material), K);
  K = K.selfadjointView<Eigen::Lower>();
}

// f = sum w B^T sigma, K = sum w B^T D_t B (theory eq. 8 with the material's tangent; D_t may be
// unsymmetric, e.g. for cracked concrete), plus the linear drilling penalty.
void ShellAssumedStrain::internal_force(const Material& material, const ShellVector& ue,
                                        const ElementHistory& history, ShellVector& f,
                                        ShellMatrix& K) const {
  f.setZero();
  K.setZero();
  const int nz = static_cast<int>(section_.zeta.size());
  for_each_point([&](int p, const ShellB& B, double w) {
    Vec5 stress;
    Mat5 D;
    lamina_update(point_material(material, p % nz), B * ue, history.view(p), stress, D);
    f.noalias() += (w * B.transpose()) * stress;
    K.noalias() += (w * B.transpose()) * (D * B);
  });
  ShellMatrix Kd = ShellMatrix::Zero();
  add_drilling(drilling_modulus(material), Kd);
  Kd = Kd.selfadjointView<Eigen::Lower>();
  f.noalias() += Kd * ue;
  K += Kd;
}

// Drilling penalty k_d int (theta.e3 - (e2.du/ds1 - e1.du/ds2)/2)^2 dA (Hughes & Brezzi 1989;
// theory eq. 10).
void ShellAssumedStrain::add_drilling(double k_d, ShellMatrix& K) const {
  const GaussRule r = gauss_legendre(3);
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      const Shape2 s = quad_shape(nodes_.n, r.x[i], r.x[j]);
      Vec3 g[3];
      base_vectors(nodes_, thickness_, s, 0.0, g);
      const Mat3 e = lamina_frame(g[0].cross(g[1]));
      Mat3 Jm;
      Jm << g[0], g[1], g[2];
      const Mat3 contra = Jm.inverse();
      Eigen::Matrix<double, 1, 54> row = Eigen::Matrix<double, 1, 54>::Zero();
      for (int a = 0; a < nodes_.n; ++a) {
        const Vec3 dN =
            s.dxi[a] * contra.row(0).transpose() + s.deta[a] * contra.row(1).transpose();
        const double ds1 = dN.dot(e.col(0)), ds2 = dN.dot(e.col(1));
        row.segment<3>(6 * a) = (-0.5 * (ds1 * e.col(1) - ds2 * e.col(0))).transpose();
        row.segment<3>(6 * a + 3) = (s.N[a] * e.col(2)).transpose();
      }
      const double dA = g[0].cross(g[1]).norm();
      K.selfadjointView<Eigen::Lower>().rankUpdate(row.transpose(), r.w[i] * r.w[j] * dA * k_d);
    }
  }
}

// M = int rho N^T N dV with N_a = [N_a I, -zeta h/2 N_a [V_a]x] (theory eq. 11).
void ShellAssumedStrain::mass(double rho, ShellMatrix& M) const {
  M.setZero();
  const GaussRule r = gauss_legendre(3), rz = gauss_legendre(2);
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      const Shape2 s = quad_shape(nodes_.n, r.x[i], r.x[j]);
      for (int k = 0; k < 2; ++k) {
        Vec3 g[3];
        base_vectors(nodes_, thickness_, s, rz.x[k], g);
        const double w = r.w[i] * r.w[j] * rz.w[k] * g[0].cross(g[1]).dot(g[2]) * rho;
        Eigen::Matrix<double, 3, 54> N = Eigen::Matrix<double, 3, 54>::Zero();
        for (int a = 0; a < nodes_.n; ++a) {
          const Vec3& V = nodes_.director[a];
          Mat3 skew;
          skew << 0, -V.z(), V.y(), V.z(), 0, -V.x(), -V.y(), V.x(), 0;
          N.block<3, 3>(0, 6 * a) = s.N[a] * Mat3::Identity();
          N.block<3, 3>(0, 6 * a + 3) = -0.5 * rz.x[k] * thickness_ * s.N[a] * skew;
        }
        M.noalias() += w * N.transpose() * N;
      }
      // Drilling inertia: rho h^3/12 N_a N_b V_a V_b^T, so that M is regular on theta . V.
      Vec3 g[3];
      base_vectors(nodes_, thickness_, s, 0.0, g);
      const double wd = r.w[i] * r.w[j] * g[0].cross(g[1]).norm() * rho * thickness_ * thickness_ *
                        thickness_ / 12.0;
      for (int a = 0; a < nodes_.n; ++a) {
        for (int b = 0; b < nodes_.n; ++b) {
          M.block<3, 3>(6 * a + 3, 6 * b + 3) +=
              wd * s.N[a] * s.N[b] * nodes_.director[a] * nodes_.director[b].transpose();
        }
      }
    }
  }
}

namespace {

// Calls visit(shape, n) at the 3x3 Gauss points of the mid-surface, n = (g1 x g2) w_i w_j: the
// weighted area vector (|n| is the area element dA).
template <class Visit>
void for_each_midsurface_point(const ShellNodes& nodes, double h, Visit&& visit) {
  const GaussRule r = gauss_legendre(3);
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      const Shape2 s = quad_shape(nodes.n, r.x[i], r.x[j]);
      Vec3 g[3];
      base_vectors(nodes, h, s, 0.0, g);
      visit(s, Vec3(g[0].cross(g[1]) * (r.w[i] * r.w[j])));
    }
  }
}

}  // namespace

// f_a = -side p int N_a (g1 x g2) dxi deta on the mid-surface (theory eq. 12).
void ShellAssumedStrain::pressure_load(int side, double p, ShellVector& f) const {
  f.setZero();
  for_each_midsurface_point(nodes_, thickness_, [&](const Shape2& s, const Vec3& n) {
    for (int a = 0; a < nodes_.n; ++a) f.segment<3>(6 * a) -= side * p * s.N[a] * n;
  });
}

void shell_follower_pressure(int n, const std::array<Vec3, 9>& x, int side, double p,
                             ShellVector& f, ShellMatrix& K) {
  f.setZero();
  K.setZero();
  const GaussRule r = gauss_legendre(3);
  const auto cross = [](const Vec3& v) {  // [v]x
    Mat3 m;
    m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
    return m;
  };
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      const Shape2 s = quad_shape(n, r.x[i], r.x[j]);
      Vec3 g1 = Vec3::Zero(), g2 = Vec3::Zero();
      for (int b = 0; b < n; ++b) g1 += s.dxi[b] * x[b], g2 += s.deta[b] * x[b];
      const double c = -side * p * r.w[i] * r.w[j];
      const Vec3 normal = g1.cross(g2);
      const Mat3 G1 = cross(g1), G2 = cross(g2);
      for (int a = 0; a < n; ++a) {
        f.segment<3>(6 * a) += c * s.N[a] * normal;
        for (int b = 0; b < n; ++b) {
          K.block<3, 3>(6 * a, 6 * b) += c * s.N[a] * (s.deta[b] * G1 - s.dxi[b] * G2);
        }
      }
    }
  }
}

// f_a = int N_a q dA on the mid-surface.
void ShellAssumedStrain::traction_load(int /*side*/, const Vec3& q, ShellVector& f) const {
  f.setZero();
  for_each_midsurface_point(nodes_, thickness_, [&](const Shape2& s, const Vec3& n) {
    for (int a = 0; a < nodes_.n; ++a) f.segment<3>(6 * a) += s.N[a] * n.norm() * q;
  });
}

double ShellAssumedStrain::area() const {
  double A = 0.0;
  for_each_midsurface_point(nodes_, thickness_,
                            [&](const Shape2&, const Vec3& n) { A += n.norm(); });
  return A;
}

Vec5 ShellAssumedStrain::strain(double xi, double eta, double zeta, const ShellVector& ue) const {
  return local_B(xi, eta, zeta) * ue;
}

// N = int sigma dz, M = int sigma z dz, Q = int tau dz, z = zeta h/2 (theory eq. 13).
ShellResultants ShellAssumedStrain::resultants(const Material& material, const ShellVector& ue,
                                               const ElementHistory& history) const {
  ShellResultants out{};
  out.membrane.setZero();
  out.moment.setZero();
  out.shear.setZero();
  Mat5 D;
  const int nz = static_cast<int>(section_.zeta.size());
  std::vector<Vec5> sig(static_cast<std::size_t>(nz));
  for (int k = 0; k < nz; ++k) {
    const auto kk = static_cast<std::size_t>(k);
    lamina_update(point_material(material, kk), strain(0, 0, section_.zeta[kk], ue),
                  history.view(4 * nz + k), sig[kk], D);
    const double w = 0.5 * thickness_ * section_.weight[kk],
                 z = 0.5 * thickness_ * section_.zeta[kk];
    out.membrane += w * sig[kk].head<3>();
    out.moment += w * z * sig[kk].head<3>();
    out.shear += w * sig[kk].tail<2>();
  }
  if (!history.store) {
    for (int k = 0; k < 3; ++k)
      lamina_update(material, strain(0, 0, k - 1.0, ue), {}, out.stress[k], D);
    return out;
  }
  // bottom-most, middle-most and top-most points of the matrix material (point 0's law)
  int lo = 0, mid = 0, hi = 0;
  for (int k = 0; k < nz; ++k) {
    const auto kk = static_cast<std::size_t>(k);
    if (&point_material(material, kk) != &point_material(material, 0)) continue;
    if (section_.zeta[kk] < section_.zeta[static_cast<std::size_t>(lo)]) lo = k;
    if (section_.zeta[kk] > section_.zeta[static_cast<std::size_t>(hi)]) hi = k;
    if (std::abs(section_.zeta[kk]) < std::abs(section_.zeta[static_cast<std::size_t>(mid)]))
      mid = k;
  }
  out.stress = {sig[static_cast<std::size_t>(lo)], sig[static_cast<std::size_t>(mid)],
                sig[static_cast<std::size_t>(hi)]};
  return out;
}

}  // namespace seiche::fem
