#pragma once
// Fluid -> structure: the nodal loads of the fluid on the wet face, in one of two forms (the
// first with two ways of sampling the pressure).
//
// pressure (the reference model's form): the pressure p_q at each wet
// point q (the face's 3 x 3 Gauss points, at the structure's current position and normal n_q)
// is the fluid's wall pressure there (sph::wall_sample: mDBC's first-order ghost interpolation at
// q + (dp/2) n_q, extrapolated to q; or, shepard_pressure, the reference model's kernel-sum
// normalised interpolation at q; no suction either way), and the consistent nodal load is
//     f_fs = - sum_q p_q n_q A_q N^T(q)      (f_fs = -Q P, Q = int N^T n N dGamma),
// distributed by fem::add_point_force (the total force and moment are those of the pressures
// on the current geometry: a conservative mapping). The pressure acts on the wet face itself,
// not the mid-surface.
//
// particle_forces: the SPH force of the fluid on each interface particle (sph::boundary_forces:
// the reaction of the fluid's pressure and artificial-viscosity terms, so that the structure
// carries exactly what the boundary holds back), applied at the particle's face point and
// distributed with N^T (fem::add_point_force). Normal forces act along the line through the face
// point; a tangential (viscous) force's moment about it, offset x F_t, is not carried. 2D: the
// force per unit width of a particle times the strip's width (Binding::width). Its
// "pressure" for the outputs is each element's normal force over its wet area.
#include <Eigen/Core>
#include <vector>

#include "coupling/interface.hpp"
#include "fem/dof_map.hpp"
#include "fem/model.hpp"
#include "sph/fluid_solver.hpp"

namespace seiche::coupling {

struct InterfaceLoad {
  Eigen::VectorXd nodal;         // over all DOFs [N, N m]
  Vec3 force = Vec3::Zero();     // the total [N]
  double wetted_area = 0.0;      // [m^2] of the wet points with fluid pressure > 0
  double peak_pressure = 0.0;    // [Pa]
  std::vector<double> pressure;  // [Pa] at each wet point (Interface::points)
};

// How pressure_load samples the fluid at a wet point q: mDBC's ghost interpolation at
// q + (dp/2) n extrapolated to q (sph::wall_sample), or the kernel-sum normalised (Shepard)
// pressure at q itself, sum_b p_b W V_b / sum_b W V_b over the fluid (sph::sample_point; dry, 0,
// where the kernel sum is below kShepardWet: a tenth of a full support's, a fifth of a wet
// wall's half support).
enum class PressureSampling { ghost, shepard };
constexpr double kShepardWet = 0.1;

// The load of the fluid's current state on the structure at displacements u (all DOFs).
InterfaceLoad pressure_load(const sph::FluidSolver& fluid, const fem::Model& model,
                            const fem::DofMap& dofs, const Interface& in, const Eigen::VectorXd& u,
                            PressureSampling sampling = PressureSampling::ghost);

// The load of the fluid's current state through the forces on the interface wall's particles,
// at displacements u (the shells' moment arms along the rotated directors); `normals`: their
// current wet-face normals (the interface's motion), for the outputs' pressure.
InterfaceLoad particle_force_load(const sph::FluidSolver& fluid, const sph::Wall& wall,
                                  const fem::Model& model, const fem::DofMap& dofs,
                                  const Interface& in, const Eigen::VectorXd& u,
                                  const std::vector<Vec3>& normals);

// The area-weighted mean pressure of each element's wet points (0 for an element with none), for
// the structure's frames.
std::vector<double> element_pressures(const Interface& in, const InterfaceLoad& load, int elements);

}  // namespace seiche::coupling
