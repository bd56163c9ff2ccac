// Nonlinear static analysis: element internal forces with material history, Newton-Raphson with
// load, displacement and arc-length control, J2 plasticity in bricks and shells.
//
// References: uniaxial bilinear stress-strain closed form (Simo & Hughes 1998, §1.2); the
// yield-line collapse pressure of a simply supported square plate, q_c = 24 M_p / a^2 with
// M_p = f_y t^2 / 4 (Johansen; e.g. Save, Massonnet & de Saxce, "Plastic Limit Analysis of Plates,
// Shells and Disks", 1997, §5); the linear static solution of the same model.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/error.hpp"
#include "fem/element_kernels.hpp"
#include "fem/material_state.hpp"
#include "fem/mesh_generators.hpp"
#include "fem/nonlinear_static.hpp"
#include "fem/output.hpp"
#include "fem_test_util.hpp"

namespace seiche::fem {
namespace {

using test::nearest_node;
using test::support;

using test::Plate;
using test::ss_plate;
using test::steel_j2;

Model one_element(ElementKind kind, const Material& mat, int points = 5) {
  Model m;
  m.materials = {mat};
  m.material_names = {"steel"};
  m.options.shell_thickness_points = points;
  if (element_traits(kind).family == ElementFamily::shell) {
    PatchSpec p = rectangle_patch(0.3, 0.2);
    p.nx = p.ny = 1;
    p.kind = kind;
    p.thickness = 0.01;
    add_patch(m.mesh, p);
    compute_directors(m.mesh);
  } else {
    add_brick_box(m.mesh, Vec3(0, 0, 0), Vec3(0.3, 0.1, 0.1), {1, 1, 1}, kind, 0);
  }
  return m;
}

ElementVector random_displacement(int n, double scale, unsigned seed) {
  std::srand(seed);
  return ElementVector::Random(n) * scale;
}

// An elastic material gives f = K u and the tangent K of the linear analyses: same integration,
// so equal to round-off (1e-12 relative).
TEST(NonlinearElement, ElasticInternalForceIsStiffnessTimesDisplacement) {
  for (ElementKind kind :
       {ElementKind::shell8, ElementKind::shell9, ElementKind::hex20, ElementKind::hex27}) {
    const Model m = one_element(kind, LinearElastic{.E = 200e9, .nu = 0.3}, 2);
    ElementMatrix K, Kt;
    element_stiffness(m, 0, K);
    const ElementVector u = random_displacement(static_cast<int>(K.rows()), 1e-4, 7);
    ElementVector f;
    element_internal_force(m, 0, u, {}, f, Kt);
    EXPECT_LE((Kt - K).norm(), 1e-12 * K.norm()) << element_name(kind);
    EXPECT_LE((f - K * u).norm(), 1e-12 * (K * u).norm()) << element_name(kind);
  }
}

// Consistent tangent: K against central differences of f on a plastic state (after a committed
// plastic step, loading further); h = 1e-7 of the strain scale gives truncation and round-off
// errors near 1e-7, so 1e-5 relative (of the tangent's norm) separates a consistent tangent from
// a wrong one (the elastic tangent is off by O(1)).
TEST(NonlinearElement, PlasticTangentMatchesFiniteDifferences) {
  for (ElementKind kind : {ElementKind::shell9, ElementKind::shell8, ElementKind::hex20}) {
    const Model m = one_element(kind, steel_j2(2e9), 5);
    MaterialHistory store;
    for (int p = 0; p < element_points(m, 0); ++p) store.add_point(J2Plasticity::history_size);
    const ElementHistory h{&store, 0};
    ElementMatrix K0, K;
    element_stiffness(m, 0, K0);
    const int n = static_cast<int>(K0.rows());
    const ElementVector u1 = random_displacement(n, 3e-3, 11), du = random_displacement(n, 1e-3, 5);
    ElementVector f;
    element_internal_force(m, 0, u1, h, f, K);
    store.commit();
    const ElementVector u2 = u1 + du;
    element_internal_force(m, 0, u2, h, f, K);
    double plastic = 0.0;
    for (double v : store.trial) plastic = std::max(plastic, std::abs(v));
    ASSERT_GT(plastic, 1e-4) << element_name(kind) << ": the state must be plastic";
    ElementMatrix Kfd(n, n);
    const double step = 1e-7 * u2.cwiseAbs().maxCoeff();
    for (int j = 0; j < n; ++j) {
      ElementVector up = u2, um = u2, fp, fm;
      ElementMatrix scratch;
      up[j] += step;
      um[j] -= step;
      element_internal_force(m, 0, up, h, fp, scratch);
      element_internal_force(m, 0, um, h, fm, scratch);
      Kfd.col(j) = (fp - fm) / (2 * step);
    }
    EXPECT_LE((K - Kfd).norm(), 1e-5 * K.norm()) << element_name(kind);
    EXPECT_GT((K0 - Kfd).norm(), 1e-2 * K.norm()) << element_name(kind) << ": not elastic";
  }
}

struct Path {
  std::vector<double> lambda, u, reaction;
  std::vector<int> iterations;
};

Path trace(Model& m, const NonlinearStaticOptions& o, int probe_dof, int reaction_dir = -1) {
  const DofMap dofs = number_dofs(m);
  const Assembler a(m, dofs);
  StructureResponse resp(a);
  NonlinearStatic ns(resp, o);
  StaticState s = ns.initial_state();
  Path p;
  ns.run(
      s,
      [&](const StaticState& st, const StaticIncrement& inc) {
        p.lambda.push_back(st.load_factor);
        p.u.push_back(st.u[probe_dof < 0 ? 0 : probe_dof]);
        p.iterations.push_back(inc.iterations);
        double r = 0.0;
        if (reaction_dir >= 0) {
          for (int n = 0; n < m.mesh.nodes(); ++n) {
            if (dofs.count[n]) r += inc.reactions[dofs.first[n] + reaction_dir];
          }
        }
        p.reaction.push_back(r);
      },
      [] { return false; });
  return p;
}

// A bar of bricks in uniaxial tension by a prescribed end displacement: the reaction follows the
// bilinear closed form sigma = f_y + E H / (E + H) (eps - f_y / E) (isotropic hardening H),
// exactly up to the Newton tolerance (homogeneous state: 1e-6 relative).
TEST(NonlinearStatic, BrickBarFollowsTheUniaxialBilinearCurve) {
  const double H = 10e9, L = 1.0, A = 0.1 * 0.1, u_end = 5e-3;
  Model m;
  m.materials = {steel_j2(H)};
  m.material_names = {"steel"};
  add_brick_box(m.mesh, Vec3(0, 0, 0), Vec3(L, 0.1, 0.1), {4, 1, 1}, ElementKind::hex20, 0);
  support(m, "xmin", "symmetry_x");
  support(m, "ymin", "symmetry_y");
  support(m, "zmin", "symmetry_z");
  Support pull;
  pull.nodes = node_set(m.mesh, "xmax");
  pull.dofs = {true, false, false, false, false, false};
  pull.value = {u_end, 0, 0, 0, 0, 0};
  m.supports.push_back(pull);
  NonlinearStaticOptions o;
  o.steps = 10;
  // Reactions summed over all supports vanish (equilibrium); the pulled end carries F.
  const DofMap dofs = number_dofs(m);
  const Assembler a(m, dofs);
  StructureResponse resp(a);
  NonlinearStatic ns(resp, o);
  StaticState s = ns.initial_state();
  std::vector<double> force, strain;
  ns.run(
      s,
      [&](const StaticState& st, const StaticIncrement& inc) {
        double F = 0.0;
        for (int n : node_set(m.mesh, "xmax")) F += inc.reactions[dofs.first[n]];
        force.push_back(F);
        strain.push_back(st.load_factor * u_end / L);
      },
      [] { return false; });
  ASSERT_EQ(force.size(), 10u);
  const double E = 200e9, fy = 250e6;
  for (std::size_t i = 0; i < force.size(); ++i) {
    const double eps = strain[i];
    const double sigma = eps * E <= fy ? E * eps : fy + E * H / (E + H) * (eps - fy / E);
    EXPECT_NEAR(-force[i] / A, -sigma, 1e-6 * sigma) << "step " << i + 1;
  }
  // The frames' brick stress (volume mean over the Gauss points, from the history) is the
  // uniaxial stress of the last step (homogeneous: 1e-6).
  const double eps_end = strain.back(), sigma_end = fy + E * H / (E + H) * (eps_end - fy / E);
  const io::UnstructuredGrid g = structure_grid(m, dofs, s.u, 1.0, &resp);
  for (const io::DataArray& d : g.cell_data) {
    if (d.name != "stress_vm_mid") continue;
    for (double vm : std::get<std::vector<double>>(d.values)) {
      EXPECT_NEAR(vm / sigma_end, 1.0, 1e-6);
    }
  }
}

// Simply supported square steel plate (quarter model, 4x4 shell9, 5 Gauss points through the
// thickness) under uniform pressure, small displacements, perfectly plastic: the pressure under
// displacement control levels off at the collapse pressure. Reference: yield line 24 M_p / a^2;
// asked: within 10% (the yield-line value is an upper bound; the layered section with 5 Gauss
// points and von Mises instead of the square (Johansen) criterion differ by a few per cent).
TEST(NonlinearStatic, SimplySupportedPlateCollapsesAtTheYieldLinePressure) {
  Plate p = ss_plate(ElementKind::shell9);
  NonlinearStaticOptions o;
  o.control = PathControl::displacement;
  o.control_dof = p.centre_dof;
  o.control_value = -0.15;  // ~5x the elastic centre deflection at collapse
  o.steps = 30;
  const Path path = trace(p.m, o, p.centre_dof);
  ASSERT_EQ(path.lambda.size(), 30u);
  const double q_max = 1e3 * *std::max_element(path.lambda.begin(), path.lambda.end());
  std::printf("collapse: q_max = %.4g Pa, yield line 24 Mp/a^2 = %.4g Pa, ratio %.4f\n", q_max,
              p.q_collapse, q_max / p.q_collapse);
  EXPECT_NEAR(q_max / p.q_collapse, 1.0, 0.10);
  // The plateau: the last fifth of the path gains less than 2% of pressure.
  EXPECT_LT(path.lambda.back() / path.lambda[path.lambda.size() * 4 / 5], 1.02);
  for (std::size_t i = 0; i < path.lambda.size(); ++i) {
    std::printf("  w = %.5f m  q = %.5g Pa  (%d iterations)\n", -path.u[i], 1e3 * path.lambda[i],
                path.iterations[i]);
  }
}

// The frames of a nonlinear run report the stresses of the history: at the plateau the centre
// element's von Mises stress at its outermost Gauss points is f_y (perfectly plastic; 1e-5, the
// plane-stress return's tolerance) and its moment M11 lies between 0.85 M_p and the 5-point
// Gauss value of the fully plastic section, 0.9449 M_p (sum w |zeta| = 0.944852 instead of 1);
// the elastic constants on the same displacements would give more than 3 M_p.
TEST(NonlinearStatic, FramesReportTheStressesOfTheHistory) {
  Plate p = ss_plate(ElementKind::shell9);
  const DofMap dofs = number_dofs(p.m);
  const Assembler a(p.m, dofs);
  StructureResponse resp(a);
  NonlinearStaticOptions o;
  o.control = PathControl::displacement;
  o.control_dof = p.centre_dof;
  o.control_value = -0.1;
  o.steps = 20;
  o.newton.monitor = false;
  NonlinearStatic ns(resp, o);
  StaticState st = ns.initial_state();
  ns.run(
      st, [](const StaticState&, const StaticIncrement&) {}, [] { return false; });
  const int centre = p.m.mesh.elements() - 1;  // the element at x = y = a/2 (last generated)
  const auto cell = [&](const io::UnstructuredGrid& g, const std::string& name, int comp) {
    for (const io::DataArray& d : g.cell_data) {
      if (d.name != name) continue;
      return std::get<std::vector<double>>(
          d.values)[static_cast<std::size_t>(centre * d.components + comp)];
    }
    ADD_FAILURE() << "no cell array " << name;
    return 0.0;
  };
  io::UnstructuredGrid plastic = structure_grid(p.m, dofs, st.u, 1.0, &resp);
  for (io::DataArray& d : material_state_arrays(resp)) plastic.cell_data.push_back(std::move(d));
  Model elastic_model = p.m;
  elastic_model.materials = {LinearElastic{.E = 200e9, .nu = 0.3}};
  const io::UnstructuredGrid elastic = structure_grid(elastic_model, dofs, st.u, 1.0);
  const double Mp = 250e6 * 0.01 * 0.01 / 4.0;
  std::printf("centre element: M11 = %.1f N m/m (elastic %.1f), Mp = %.1f, vm_top = %.4g Pa\n",
              cell(plastic, "moment", 0), cell(elastic, "moment", 0), Mp,
              cell(plastic, "stress_vm_top", 0));
  EXPECT_NEAR(cell(plastic, "stress_vm_top", 0) / 250e6, 1.0, 1e-5);
  EXPECT_NEAR(cell(plastic, "stress_vm_bot", 0) / 250e6, 1.0, 1e-5);
  EXPECT_GT(std::abs(cell(plastic, "moment", 0)), 0.85 * Mp);
  EXPECT_LT(std::abs(cell(plastic, "moment", 0)), 0.9449 * Mp);
  EXPECT_GT(std::abs(cell(elastic, "moment", 0)), 3.0 * Mp);
  EXPECT_GT(cell(plastic, "yielded_layers", 0), 3.5);
}

// Arc length on plate p until the centre deflects by 0.1 m (the load-factor limit out of reach),
// the first arc 1/steps of the linear response.
NonlinearStaticOptions arc_to_deflection(const Plate& p, int steps) {
  NonlinearStaticOptions arc;
  arc.control = PathControl::arc_length;
  arc.control_dof = p.centre_dof;
  arc.control_value = -0.10;
  arc.max_load_factor = 1e3;
  arc.steps = steps;
  return arc;
}

// Arc length on the same plate reaches the same plateau (2%) as displacement control.
TEST(NonlinearStatic, ArcLengthTracesThePlateToTheSamePlateau) {
  Plate p = ss_plate(ElementKind::shell9);
  NonlinearStaticOptions o;
  o.control = PathControl::displacement;
  o.control_dof = p.centre_dof;
  o.control_value = -0.10;
  o.steps = 20;
  const Path disp = trace(p.m, o, p.centre_dof);
  const Path path = trace(p.m, arc_to_deflection(p, 10), p.centre_dof);
  const double q_disp = disp.lambda.back(), q_arc = path.lambda.back();
  std::printf(
      "arc length: %zu increments to w = %.4f m, q = %.5g kPa (displacement control "
      "%.5g kPa)\n",
      path.lambda.size(), -path.u.back(), q_arc, q_disp);
  EXPECT_NEAR(q_arc / q_disp, 1.0, 0.02);
}

// A restart continues the path exactly: arc length on the plastic plate, stopped after 3
// increments and continued by a new solver from the state and the committed history, ends
// bitwise on the uninterrupted run (same thread count; the arc size, its direction and the
// tangent solver travel in StaticState).
TEST(NonlinearStatic, ContinuingFromAStateGivesTheUninterruptedPath) {
  Plate p = ss_plate(ElementKind::shell9);
  const NonlinearStaticOptions arc = arc_to_deflection(p, 40);
  const DofMap dofs = number_dofs(p.m);
  const Assembler a(p.m, dofs);
  const auto trace_from = [&](StaticState& s, StructureResponse& resp, long stop_after) {
    NonlinearStatic ns(resp, arc);
    std::vector<double> lambda;
    ns.run(
        s, [&](const StaticState& st, const StaticIncrement&) { lambda.push_back(st.load_factor); },
        [&] { return stop_after > 0 && s.step >= stop_after; });
    return lambda;
  };
  StructureResponse whole(a);
  StaticState end = NonlinearStatic(whole, arc).initial_state();
  const std::vector<double> lambda = trace_from(end, whole, 0);
  ASSERT_GT(lambda.size(), 5u);

  StructureResponse first(a);
  StaticState mid = NonlinearStatic(first, arc).initial_state();
  trace_from(mid, first, 3);
  ASSERT_EQ(mid.step, 3);
  StructureResponse second(a);
  second.restore(first.snapshot());
  const std::vector<double> rest = trace_from(mid, second, 0);
  ASSERT_EQ(mid.step, end.step);
  ASSERT_EQ(rest.size() + 3, lambda.size());
  for (std::size_t i = 0; i < rest.size(); ++i) EXPECT_EQ(rest[i], lambda[i + 3]) << i;
  for (Eigen::Index k = 0; k < end.u.size(); ++k) ASSERT_EQ(mid.u[k], end.u[k]) << "DOF " << k;
}

// Under load control a pressure above the collapse pressure has no equilibrium: the increment is
// bisected max_cuts times, then the run stops with a diagnosis that names the way on.
TEST(NonlinearStatic, LoadBeyondCollapseStopsWithADiagnosis) {
  Plate p = ss_plate(ElementKind::shell9);
  p.m.pressure_loads[0].pressure = 1.5 * p.q_collapse;
  NonlinearStaticOptions o;
  o.steps = 4;
  o.newton.max_cuts = 3;
  o.newton.max_iterations = 12;
  try {
    trace(p.m, o, p.centre_dof);
    FAIL() << "expected a NumericalError";
  } catch (const core::NumericalError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("Newton-Raphson failed in increment"), std::string::npos) << msg;
    EXPECT_NE(msg.find("3 bisections"), std::string::npos) << msg;
    EXPECT_NE(msg.find("arc_length"), std::string::npos) << msg;
  }
}

// Elastic material under load control: the nonlinear path ends at the linear static solution
// (round-off and Newton tolerance: 1e-9 relative).
TEST(NonlinearStatic, ElasticLoadControlMatchesLinearStatic) {
  Plate p = ss_plate(ElementKind::shell8);
  p.m.materials = {LinearElastic{.E = 200e9, .nu = 0.3}};
  const test::Solved lin = test::solve(p.m);
  NonlinearStaticOptions o;
  o.steps = 3;
  const Path path = trace(p.m, o, p.centre_dof);
  ASSERT_EQ(path.lambda.size(), 3u);
  EXPECT_NEAR(path.u.back(), lin.r.u[p.centre_dof], 1e-9 * std::abs(lin.r.u[p.centre_dof]));
  for (int it : path.iterations) EXPECT_LE(it, 2);  // one correction, one check
}

// A layered section (elastic matrix in n equal layers, two elastic bar layers) integrates the
// transformed-section bending stiffness: a cantilever strip under an end load deflects
// P L^3 / (3 EI) + P L / (kappa G b h) with EI = b [E_c h^3 / 12 (1 - 1/n^2) + 2 E_s A z^2]
// (the midpoint rule's exact sum of zeta^2 over n layers: (2/3)(1 - 1/n^2)). Tolerance 1%: the
// shell strip against Timoshenko beam theory (the cantilever test of the linear shells is
// within 0.5%).
TEST(NonlinearStatic, LayeredSectionGivesTheTransformedSectionStiffness) {
  const double L = 2.0, b = 0.2, h = 0.1, Ec = 30e9, Es = 200e9, A = 1.0e-3, z = 0.035, P = 100;
  const int n = 20;
  Model m;
  m.materials = {LinearElastic{.E = Ec, .nu = 0.0}};
  m.material_names = {"concrete"};
  LayeredSection sec{.name = "rc", .matrix = 0, .layers = n};
  const RebarLayer bar{.E = Es, .fy = 1e12};
  sec.bars = {{.z = -z, .area = A, .law = bar}, {.z = z, .area = A, .law = bar}};
  m.sections = {sec};
  PatchSpec spec = rectangle_patch(L, b);
  spec.nx = 8;
  spec.ny = 1;
  spec.kind = ElementKind::shell9;
  spec.thickness = h;
  add_patch(m.mesh, spec);
  compute_directors(m.mesh);
  m.element_section.assign(static_cast<std::size_t>(m.mesh.elements()), 0);
  support(m, "xmin", "fixed");
  const std::vector<int>& tip = node_set(m.mesh, "xmax");
  m.nodal_loads.push_back(
      {tip, Vec3(0, 0, -P / static_cast<double>(tip.size())), Vec3::Zero(), {}});
  const DofMap dofs = number_dofs(m);
  const int probe = dofs.first[nearest_node(m.mesh, Vec3(L, b / 2, 0))] + 2;
  NonlinearStaticOptions o;
  o.steps = 1;
  const Path path = trace(m, o, probe);
  const double EI = b * (Ec * h * h * h / 12.0 * (1.0 - 1.0 / (n * n)) + 2.0 * Es * A * z * z);
  const double w = P * L * L * L / (3.0 * EI) + P * L / (5.0 / 6.0 * Ec / 2.0 * b * h);
  EXPECT_NEAR(-path.u.back() / w, 1.0, 0.01);
  // Without the bars the strip is 1.19 times as flexible: the bars really are in the section
  // (a 1% check resolves them).
  EXPECT_GT(EI / (b * Ec * h * h * h / 12.0), 1.15);
  std::printf("layered strip: w = %.6e m, beam theory %.6e m\n", -path.u.back(), w);
}

}  // namespace
}  // namespace seiche::fem
