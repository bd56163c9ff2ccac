#include "coupling/load_transfer.hpp"

#include <algorithm>

#include "fem/face_quadrature.hpp"
#include "fem/surface.hpp"
#include "sph/boundary/boundary_forces.hpp"
#include "sph/boundary/wall_pressure.hpp"
#include "sph/probes.hpp"

namespace seiche::coupling {

namespace {

double sampled_pressure(const sph::FluidSolver& fluid, const Placed& q, PressureSampling sampling) {
  if (sampling == PressureSampling::ghost) {
    return sph::wall_sample(fluid, q.x, q.normal, 0.5 * fluid.params().dp).pressure;
  }
  const sph::PointSample s = sph::sample_point(fluid, q.x);
  return s.kernel_sum >= kShepardWet ? std::max(0.0, s.pressure) : 0.0;
}

}  // namespace

InterfaceLoad pressure_load(const sph::FluidSolver& fluid, const fem::Model& model,
                            const fem::DofMap& dofs, const Interface& in, const Eigen::VectorXd& u,
                            PressureSampling sampling) {
  InterfaceLoad load{.nodal = Eigen::VectorXd::Zero(dofs.total)};
  load.pressure.reserve(in.points.size());
  const std::vector<Vec3> directors = fem::current_directors(model, dofs, u);
  for (const WetPoint& w : in.points) {
    const Placed q = place(model, dofs, in, w.at, u, directors);
    const double p = sampled_pressure(fluid, q, sampling);
    load.pressure.push_back(p);
    if (p <= 0.0) continue;
    const Vec3 F = -p * w.area * q.normal;  // -p n A
    const fem::Face& face = in.faces[static_cast<std::size_t>(w.at.face)];
    fem::add_point_force(model, dofs, face.element, w.at.natural, F, load.nodal, &directors);
    load.force += F;
    load.wetted_area += w.area;
    load.peak_pressure = std::max(load.peak_pressure, p);
  }
  return load;
}

InterfaceLoad particle_force_load(const sph::FluidSolver& fluid, const sph::Wall& wall,
                                  const fem::Model& model, const fem::DofMap& dofs,
                                  const Interface& in, const Eigen::VectorXd& u,
                                  const std::vector<Vec3>& normals) {
  InterfaceLoad load{.nodal = Eigen::VectorXd::Zero(dofs.total)};
  const std::vector<Vec3> forces = sph::boundary_forces(fluid, wall);
  const std::vector<Vec3> directors = fem::current_directors(model, dofs, u);
  std::vector<double> normal(in.faces.size()), area(in.faces.size());
  for (const WetPoint& w : in.points) area[static_cast<std::size_t>(w.at.face)] += w.area;
  for (std::size_t i = 0; i < forces.size(); ++i) {
    const Binding& b = in.particles[i];
    const fem::Face& face = in.faces[static_cast<std::size_t>(b.face)];
    const Vec3 F = b.width * forces[i];  // 2D: per unit width times the strip's width
    fem::add_point_force(model, dofs, face.element, b.natural, F, load.nodal, &directors);
    load.force += F;
    normal[static_cast<std::size_t>(b.face)] -= F.dot(normals[i]);
  }
  for (std::size_t k = 0; k < in.faces.size(); ++k) {
    normal[k] /= area[k];  // the face's mean pressure [Pa]
    if (normal[k] > 0.0) load.wetted_area += area[k];
    load.peak_pressure = std::max(load.peak_pressure, normal[k]);
  }
  for (const WetPoint& w : in.points)
    load.pressure.push_back(normal[static_cast<std::size_t>(w.at.face)]);
  return load;
}

std::vector<double> element_pressures(const Interface& in, const InterfaceLoad& load,
                                      int elements) {
  std::vector<double> force(static_cast<std::size_t>(elements)), area(force.size());
  for (std::size_t k = 0; k < load.pressure.size(); ++k) {
    const auto e =
        static_cast<std::size_t>(in.faces[static_cast<std::size_t>(in.points[k].at.face)].element);
    force[e] += load.pressure[k] * in.points[k].area;
    area[e] += in.points[k].area;
  }
  for (std::size_t e = 0; e < force.size(); ++e)
    force[e] = area[e] > 0.0 ? force[e] / area[e] : 0.0;
  return force;
}

}  // namespace seiche::coupling
