#include "coupling/coupled_case.hpp"

#include <fmt/format.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <set>

#include "core/error.hpp"
#include "core/stop_signal.hpp"
#include "core/strings.hpp"
#include "fem/analysis_type.hpp"
#include "fem/case_builder.hpp"
#include "fem/mesh.hpp"
#include "geometry/obstacles.hpp"
#include "geometry/wall_surface.hpp"
#include "sph/setup.hpp"

namespace seiche::coupling {

namespace {

sph::WallSpec& replaced_wall(const CouplingSpec& spec, sph::FluidSpec& fluid) {
  const auto w = std::find_if(fluid.walls.begin(), fluid.walls.end(),
                              [&](const sph::WallSpec& x) { return x.name == spec.fluid_wall; });
  if (w == fluid.walls.end()) {
    std::vector<std::string> names;
    for (const sph::WallSpec& x : fluid.walls) names.push_back("\"" + x.name + "\"");
    spec.fluid_wall_origin.fail(fmt::format(
        "the fluid has no wall named \"{}\" (its walls: {}); name the "
        "[[fluid.boundary.walls]] entry the structure replaces",
        spec.fluid_wall, names.empty() ? std::string("none") : core::join(names, ", ")));
  }
  if (w->motion == sph::MotionType::oscillating) {
    spec.fluid_wall_origin.fail(
        fmt::format("wall \"{}\" has a prescribed motion; the structure moves the wall it "
                    "replaces: give it motion = \"fixed\" or \"external\"",
                    spec.fluid_wall));
  }
  return *w;
}

// The side of a plane wall its fluid is on (geometry::Plane): `normal` in 2D; u x v in 3D, turned
// towards `normal` when one is given.
Vec3 fluid_side(const geometry::Plane& p, int dim) {
  if (dim == 2) return p.normal;
  const Vec3 n = p.u.cross(p.v);
  return p.normal.dot(n) < 0.0 ? Vec3(-n) : n;
}

// Every foot point of the interface on the replaced wall's surface (within dp/2); on a plane
// wall, the wet normal towards the wall's fluid side.
void check_on_wall(const CouplingSpec& spec, const geometry::SampledSurface& s,
                   const geometry::WallSurface& wall, double dp, int dim) {
  const auto* plane = std::get_if<geometry::PlaneSurface>(&wall);
  for (std::size_t i = 0; i < s.foot.size(); ++i) {
    const Vec3& f = s.foot[i];
    const double off = (geometry::closest_point(wall, f, dim) - f).norm();
    if (off > 0.5 * dp) {
      spec.wet_faces_origin.fail(fmt::format(
          "the wet face set \"{}\" does not touch the fluid where wall \"{}\" is: its point "
          "({:.4g}, {:.4g}, {:.4g}) lies {:.3g} m from the wall's surface (more than dp/2 = "
          "{:g} m); make the structure's wet face coincide with the wall it replaces",
          spec.wet_faces, spec.fluid_wall, f.x(), f.y(), f.z(), off, 0.5 * dp));
    }
    if (plane && s.normal[i].dot(fluid_side(plane->plane, dim)) <= 0.0) {
      spec.wet_faces_origin.fail(fmt::format(
          "the wet face set \"{}\" faces away from the fluid at ({:.4g}, {:.4g}, {:.4g}): its "
          "normal points to the side where wall \"{}\" has its particles; use the face set of "
          "the shell's other side (top/bottom)",
          spec.wet_faces, f.x(), f.y(), f.z(), spec.fluid_wall));
    }
  }
}

// A box fluid block that holds interface particles (deeper than dp/2 inside it) would put water
// inside the structure; other shapes are left to the fluid's own clearance (their particles
// within 0.9 dp of a boundary particle are dropped).
void refuse_overlapping_blocks(const CouplingSpec& spec, const sph::FluidSpec& fluid,
                               const geometry::SampledSurface& s, double dp, int dim) {
  for (std::size_t k = 0; k < fluid.blocks.size(); ++k) {
    const auto* box = std::get_if<geometry::Box>(&fluid.blocks[k].region);
    if (!box) continue;
    const Vec3 margin = Vec3::Constant(0.5 * dp);
    const geometry::SolidBox deeper{{box->min + margin, box->max - margin}};
    for (const Vec3& x : s.particles) {
      if (!geometry::inside(deeper, x, dim)) continue;
      fluid.blocks[k].origin.fail(fmt::format(
          "this fluid block overlaps the structure: the interface particle at ({:.4g}, {:.4g}, "
          "{:.4g}) behind the wet face set \"{}\" lies inside it; end the block at the "
          "structure's wet face",
          x.x(), x.y(), x.z(), spec.wet_faces));
    }
  }
}

}  // namespace

sph::FluidSpec estimated_fluid(const CouplingSpec& spec, sph::FluidSpec fluid) {
  for (sph::WallSpec& w : fluid.walls) {
    if (w.name != spec.fluid_wall) continue;
    if (auto* plane = std::get_if<geometry::PlaneSurface>(&w.surface)) {
      plane->plane.extend_edges = false;
    }
  }
  return fluid;
}

void check_coupling(const CouplingSpec& spec, const sph::FluidSpec& fluid,
                    const fem::StructureSpec& structure) {
  const fem::AnalysisType type = structure.analysis.type;
  if (type != fem::AnalysisType::linear_transient &&
      type != fem::AnalysisType::nonlinear_transient) {
    spec.analysis_origin.fail(fmt::format(
        "a coupled structure steps in time with the fluid: use type = \"{}\" or \"{}\" (its dt "
        "is the coupling step), not \"{}\"",
        fem::name(fem::AnalysisType::linear_transient),
        fem::name(fem::AnalysisType::nonlinear_transient), fem::name(type)));
  }
  const double dt_s = structure.analysis.newmark.dt;
  if (const auto& dt_f = fluid.params.time.dt_fixed) {
    const double ratio = dt_s / *dt_f;
    if (std::abs(ratio - std::round(ratio)) > 1e-9 * ratio || ratio < 1.0 - 1e-9) {
      spec.dt_origin.fail(fmt::format(
          "the coupling step (structure.analysis.dt = {:g} s) must be a whole multiple of the "
          "fluid's fixed dt = {:g} s (it is {:.6g} of them); make it {:g} or {:g} s",
          dt_s, *dt_f, ratio, std::max(1.0, std::floor(ratio)) * *dt_f, std::ceil(ratio) * *dt_f));
    }
  }
}

void refuse_absolute_ground_frame(const config::TableView& fluid_table,
                                  const sph::FluidSpec& fluid) {
  if (!fluid.params.ground || fluid.params.frame != sph::GroundFrame::absolute) return;
  fluid_table.origin("frame").fail(
      "a coupled fluid is solved in the tank frame, with the structure relative to the ground "
      "(docs/theory-coupling.md \"Ground motion\"): remove frame = \"absolute\" or give it "
      "\"relative\"");
}

// A Westergaard added mass (fem/added_mass.hpp) on a wet face would count the water's inertia
// twice: the fluid carries it there. (The other side of a wet shell may have one.)
void refuse_added_mass_on_wet_faces(const CouplingSpec& spec, const fem::Model& model,
                                    const std::vector<fem::Face>& faces) {
  std::set<std::pair<int, int>> wet;
  for (const fem::Face& f : faces) wet.insert({f.element, f.side});
  for (const fem::AddedMass& a : model.added_masses) {
    for (const fem::Face& f : a.faces) {
      if (!wet.count({f.element, f.side})) continue;
      spec.wet_faces_origin.fail(fmt::format(
          "the face set \"{}\" has an added mass ([[structure.added_mass]] on \"{}\") on its "
          "face of element {}: the coupled fluid carries the water's inertia there itself; "
          "remove the added mass, or put it on faces the fluid does not wet",
          spec.wet_faces, a.name, f.element));
    }
  }
}

CoupledFluid couple_fluid(const CouplingSpec& spec, const sph::FluidSpec& fluid,
                          const fem::Model& model) {
  CoupledFluid out{.fluid = fluid};
  sph::WallSpec& wall = replaced_wall(spec, out.fluid);
  const sph::FluidParams& p = fluid.params;
  const std::vector<fem::Face>& faces = spec.wet_faces_origin.prefix_errors(
      [&] { return fem::face_set(model.mesh, spec.wet_faces); });
  refuse_added_mass_on_wet_faces(spec, model, faces);
  out.interface = make_interface(
      model, faces, spec.wet_faces, p.dp,
      geometry::WallLayers{sph::resolve_layers(fluid.layers, p), p.boundary.staggered}, p.dim);
  geometry::SampledSurface s = sampled_surface(
      model, fem::number_dofs(model), out.interface,
      fmt::format("interface (wet face set \"{}\" of the structure)", spec.wet_faces));
  check_on_wall(spec, s, wall.surface, p.dp, p.dim);
  refuse_overlapping_blocks(spec, fluid, s, p.dp, p.dim);
  wall.surface = std::move(s);
  wall.motion = sph::MotionType::external;
  return out;
}

std::unique_ptr<Coupler> build_coupled(const CouplingSpec& spec, const sph::FluidSpec& fluid,
                                       const sph::FluidRunSpec& run,
                                       const fem::StructureSpec& structure,
                                       const std::filesystem::path& out_dir) {
  check_coupling(spec, fluid, structure);
  std::unique_ptr<fem::StructureSolver> solid;
  {
    const core::RunPhase phase("the structure's set-up (mesh, numbering, assembly, factorisation)");
    solid = std::make_unique<fem::StructureSolver>(fem::build_structure(structure), out_dir);
  }
  const core::RunPhase phase("the fluid's set-up with the interface (particles, walls, probes)");
  CoupledFluid coupled = couple_fluid(spec, fluid, solid->structure_case().model);
  auto liquid =
      std::make_unique<sph::FluidParticipant>(sph::build_fluid(coupled.fluid), run, out_dir);
  return std::make_unique<Coupler>(spec, std::move(coupled.interface), std::move(liquid),
                                   std::move(solid), run.csv_interval, out_dir);
}

}  // namespace seiche::coupling
