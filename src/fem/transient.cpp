#include "fem/transient.hpp"

#include "core/error.hpp"
#include "core/stop_signal.hpp"

namespace seiche::fem {

namespace {

// The rows of A (all DOFs) of the prescribed DOFs, in DofMap::prescribed order.
SparseMatrix prescribed_rows(const DofMap& dofs, const SparseMatrix& A) {
  SparseMatrix P(static_cast<Eigen::Index>(dofs.prescribed.size()), A.rows());
  std::vector<Eigen::Triplet<double>> ones;
  for (std::size_t i = 0; i < dofs.prescribed.size(); ++i) {
    ones.emplace_back(static_cast<int>(i), dofs.prescribed[i], 1.0);
  }
  P.setFromTriplets(ones.begin(), ones.end());
  return P * A;
}

}  // namespace

Newmark::Newmark(const Assembler& asmb, const NewmarkOptions& opt) : asmb_(asmb), opt_(opt) {
  if (opt.alpha < -1.0 / 3.0 - 1e-12 || opt.alpha > 0.0) {
    throw core::InputError("HHT alpha must lie in [-1/3, 0], got " + std::to_string(opt.alpha));
  }
  require_linear_materials(asmb.model().materials, asmb.model().material_names,
                           asmb.model().mesh.material, "linear transient analysis");
  beta_ = 0.25 * (1.0 - opt.alpha) * (1.0 - opt.alpha);
  gamma_ = 0.5 - opt.alpha;
  // A stop point between the steps of this set-up (each up to a few tenths of a second on a
  // large mesh; core/stop_signal.hpp).
  K_ = asmb.stiffness();
  core::stop_point();
  Kff_ = asmb.free_block(K_);
  core::stop_point();
  set_up_mass(asmb);
  core::stop_point();
  Kp_ = prescribed_rows(asmb.dofs(), K_);
  if (!opt.lumped_mass) Mp_ = prescribed_rows(asmb.dofs(), M_);
  if (own_damping_mass_ && !opt.lumped_mass) Mdp_ = prescribed_rows(asmb.dofs(), Md_);
  core::stop_point();
  loads_ = ExternalLoads(asmb, [this](const Eigen::VectorXd& x) { return full_mass_times(x); });
  core::stop_point();
  effective_ = factor_effective(opt.dt);
}

// The inertia mass M (+ M_a) and, with an added mass, the structure's own for the damping.
void Newmark::set_up_mass(const Assembler& asmb) {
  own_damping_mass_ = asmb.has_added_mass() && opt_.rayleigh_mass != 0.0;  // else M_d unused
  if (opt_.lumped_mass) {
    mdiag_full_ = asmb.total_lumped_mass();
    mdiag_ = asmb.to_free(mdiag_full_);
    Mlumped_ff_ = SparseMatrix(Kff_.rows(), Kff_.cols());
    Mlumped_ff_.setIdentity();
    Mlumped_ff_ = mdiag_.asDiagonal() * Mlumped_ff_;
    if (own_damping_mass_) mddiag_full_ = asmb.lumped_mass(), mddiag_ = asmb.to_free(mddiag_full_);
    return;
  }
  M_ = asmb.consistent_mass();
  core::stop_point();
  if (own_damping_mass_) Md_ = M_, Mdff_ = asmb.free_block(Md_);
  if (asmb.has_added_mass()) M_ += asmb.added_mass();
  Mff_ = asmb.free_block(M_);
  mass_solver_.factor(Mff_, asmb.dofs());
}

// C = a_M M_d + b_K K (M_d the structure's own mass); effective matrix of the a_{n+1} unknowns
// (HHT 1977, eq. 2.3).
LinearSolver Newmark::factor_effective(double h) const {
  const double c1 = (1 + opt_.alpha) * gamma_ * h, c2 = (1 + opt_.alpha) * beta_ * h * h;
  const SparseMatrix& M = opt_.lumped_mass ? Mlumped_ff_ : Mff_;
  SparseMatrix A = (c1 * opt_.rayleigh_stiffness + c2) * Kff_;
  if (!own_damping_mass_) {
    A += (1.0 + c1 * opt_.rayleigh_mass) * M;
  } else if (opt_.lumped_mass) {
    SparseMatrix D(Kff_.rows(), Kff_.cols());
    D.setIdentity();
    A += M + SparseMatrix(Eigen::VectorXd(c1 * opt_.rayleigh_mass * mddiag_).asDiagonal() * D);
  } else {
    A += M + c1 * opt_.rayleigh_mass * Mdff_;
  }
  LinearSolver solver;
  solver.factor(A, asmb_.dofs());
  return solver;
}

const LinearSolver& Newmark::effective(double h) const {
  if (h == opt_.dt) return effective_;
  for (const auto& [length, solver] : substep_effective_) {
    if (length == h) return solver;
  }
  substep_effective_.emplace_back(h, factor_effective(h));
  return substep_effective_.back().second;
}

Eigen::VectorXd Newmark::mass_times(const Eigen::VectorXd& x) const {
  return opt_.lumped_mass ? Eigen::VectorXd(mdiag_.cwiseProduct(x)) : Eigen::VectorXd(Mff_ * x);
}

Eigen::VectorXd Newmark::full_mass_times(const Eigen::VectorXd& x) const {
  return opt_.lumped_mass ? Eigen::VectorXd(mdiag_full_.cwiseProduct(x)) : Eigen::VectorXd(M_ * x);
}

Eigen::VectorXd Newmark::damping_mass_times(const Eigen::VectorXd& x) const {
  if (!own_damping_mass_) return mass_times(x);
  return opt_.lumped_mass ? Eigen::VectorXd(mddiag_.cwiseProduct(x)) : Eigen::VectorXd(Mdff_ * x);
}

Eigen::VectorXd Newmark::full_damping_mass_times(const Eigen::VectorXd& x) const {
  if (!own_damping_mass_) return full_mass_times(x);
  return opt_.lumped_mass ? Eigen::VectorXd(mddiag_full_.cwiseProduct(x))
                          : Eigen::VectorXd(Md_ * x);
}

// u_p(t) and its central differences v_p = (u_+ - u_-) / 2dt, a_p = (u_+ - 2 u_p + u_-) / dt^2.
Newmark::Motion Newmark::prescribed_motion(double t) const {
  const double dt = opt_.dt;
  const Eigen::VectorXd um = asmb_.prescribed(t - dt), up = asmb_.prescribed(t + dt);
  Motion m{asmb_.prescribed(t), {}, {}};
  m.v = (up - um) / (2 * dt);
  m.a = (up - 2 * m.u + um) / (dt * dt);
  return m;
}

DynamicState Newmark::initial_state(double t0) const {
  const Motion p = prescribed_motion(t0);
  DynamicState s;
  s.t = t0;
  s.u = p.u;
  s.v = p.v;
  s.a = p.a;
  equilibrate(s);
  return s;
}

DynamicState Newmark::static_state(double t0) const {
  const Motion p = prescribed_motion(t0);
  LinearSolver solver;
  solver.factor(Kff_, asmb_.dofs());
  DynamicState s;
  s.t = t0;
  s.u = asmb_.to_full(solver.solve(free_load(t0, p)), p.u);  // K_ff u_f = f_f - K_fp u_p - ...
  s.v = p.v;
  s.a = p.a;
  equilibrate(s);
  return s;
}

// f - K_fp u_p - C_fp v_p with C = a_M M + b_K K (free rows of the full products).
Eigen::VectorXd Newmark::free_load(double t, const Motion& p) const {
  if (p.u.squaredNorm() == 0.0 && p.v.squaredNorm() == 0.0)
    return asmb_.to_free(loads_.external_load(t));
  Eigen::VectorXd f = loads_.external_load(t) - K_ * (p.u + opt_.rayleigh_stiffness * p.v);
  if (opt_.rayleigh_mass != 0.0) f -= opt_.rayleigh_mass * full_damping_mass_times(p.v);
  return asmb_.to_free(f);
}

// a_f = M_ff^-1 (f - K u - C v - M_fp a_p)_f at the state's time (all products over all DOFs).
void Newmark::equilibrate(DynamicState& s) const {
  const Motion p = prescribed_motion(s.t);
  s.f = free_load(s.t, p);
  const Eigen::VectorXd ap =
      s.a - asmb_.to_full(asmb_.to_free(s.a), Eigen::VectorXd::Zero(s.a.size()));
  Eigen::VectorXd r =
      loads_.external_load(s.t) - K_ * (s.u + opt_.rayleigh_stiffness * s.v) - full_mass_times(ap);
  if (opt_.rayleigh_mass != 0.0) r -= opt_.rayleigh_mass * full_damping_mass_times(s.v);
  const Eigen::VectorXd rf = asmb_.to_free(r);
  const Eigen::VectorXd a =
      opt_.lumped_mass ? Eigen::VectorXd(rf.cwiseQuotient(mdiag_)) : mass_solver_.solve(rf);
  s.a = asmb_.to_full(a, ap);
}

// One HHT-alpha step: solve for a_{n+1}, then the Newmark updates (HHT 1977, eqs 2.1-2.3); the
// prescribed motion enters as -M_fp a_p(t_{n+1}) and the HHT-weighted -(K_fp u_p + C_fp v_p).
void Newmark::step(DynamicState& s, double dt) const {
  const double al = opt_.alpha, t1 = s.t + dt;
  const Motion p = prescribed_motion(t1);
  const Eigen::VectorXd un = asmb_.to_free(s.u), vn = asmb_.to_free(s.v), an = asmb_.to_free(s.a);
  const Eigen::VectorXd ut = un + dt * vn + dt * dt * (0.5 - beta_) * an;
  const Eigen::VectorXd vt = vn + dt * (1.0 - gamma_) * an;
  // Loads including the stiffness and damping coupling of prescribed DOFs, at t_n and t_{n+1}.
  const Eigen::VectorXd f1 = free_load(t1, p);
  const Eigen::VectorXd& f0 = s.f;
  // C v = a_M M v + b_K K v; the K products are merged: (1+al)(b_K vt + ut) - al (b_K vn + un).
  const double bk = opt_.rayleigh_stiffness, am = opt_.rayleigh_mass;
  Eigen::VectorXd rhs = (1 + al) * f1 - al * f0 -
                        Kff_ * Eigen::VectorXd((1 + al) * (bk * vt + ut) - al * (bk * vn + un));
  if (am != 0.0) rhs -= am * damping_mass_times(Eigen::VectorXd((1 + al) * vt - al * vn));
  if (p.a.squaredNorm() != 0.0) rhs -= asmb_.to_free(full_mass_times(p.a));
  const Eigen::VectorXd a1 = effective(dt).solve(rhs);
  s.u = asmb_.to_full(ut + beta_ * dt * dt * a1, p.u);
  s.v = asmb_.to_full(vt + gamma_ * dt * a1, p.v);
  s.a = asmb_.to_full(a1, p.a);
  s.t = t1;
  s.f = f1;
}

// r_p = K_p. (u + b_K v) + M_p. a + a_M M_d,p. v - f_p (the rows of the prescribed DOFs only;
// M_d = M without an added mass).
Eigen::VectorXd Newmark::reactions(const DynamicState& s) const {
  const std::vector<int>& p = asmb_.dofs().prescribed;
  const Eigen::VectorXd f = loads_.external_load(s.t);
  Eigen::VectorXd rp = Kp_ * Eigen::VectorXd(s.u + opt_.rayleigh_stiffness * s.v);
  const Eigen::VectorXd av = opt_.rayleigh_mass * s.v;
  if (!opt_.lumped_mass) rp += Mp_ * s.a + (own_damping_mass_ ? Mdp_ : Mp_) * av;
  const Eigen::VectorXd& md = own_damping_mass_ ? mddiag_full_ : mdiag_full_;
  Eigen::VectorXd r = Eigen::VectorXd::Zero(s.u.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto k = static_cast<Eigen::Index>(i);
    const int g = p[i];
    if (opt_.lumped_mass) rp[k] += mdiag_full_[g] * s.a[g] + md[g] * av[g];
    r[g] = rp[k] - f[g];
  }
  return r;
}

double Newmark::kinetic_energy(const DynamicState& s) const {
  return 0.5 * s.v.dot(full_mass_times(s.v));
}

double Newmark::strain_energy(const DynamicState& s) const {
  return 0.5 * s.u.dot(K_ * s.u);
}

}  // namespace seiche::fem
