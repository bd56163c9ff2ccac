#include "sph/setup.hpp"

#include <fmt/format.h>

#include <cmath>

#include "core/error.hpp"
#include "geometry/lattice.hpp"
#include "geometry/obstacles.hpp"
#include "geometry/proximity.hpp"
#include "geometry/wall_surface.hpp"
#include "geometry/walls.hpp"
#include "sph/eos_tait.hpp"
#include "sph/read_params.hpp"
#include "sph/registry.hpp"

namespace seiche::sph {

namespace {

using config::TableView;

// Fluid points of one block and the block's horizontal footprint and top.
struct Block {
  std::vector<Vec3> points;
  Vec3 lo, hi;  // bounding box
};

// Runs a geometry call, prefixing its InputError with the case-file position of `where`.
template <class F>
auto at(const TableView& where, F&& f) {
  try {
    return f();
  } catch (const core::InputError& e) {
    where.fail("shape", e.what());
  }
}

Block read_block(const TableView& b, double dp, int dim) {
  const std::string shape = b.string("shape");
  Block block;
  if (shape == "box") {
    const geometry::Box box{b.vec3("min"), b.vec3("max")};
    block.points = at(b, [&] {
      geometry::validate(box, dp, dim);
      return geometry::fill_box(box, dp, dim);
    });
    block.lo = box.min;
    block.hi = box.max;
  } else if (shape == "cylinder") {
    const geometry::Cylinder c{b.vec3("base"), b.real("radius"), b.real("height")};
    block.points = at(b, [&] {
      geometry::validate(c, dp, dim);
      return geometry::fill_cylinder(c, dp, dim);
    });
    block.lo = c.base - Vec3(c.radius, c.radius, 0.0);
    block.hi = c.base + Vec3(c.radius, c.radius, c.height);
  } else {
    const geometry::Polygon poly{b.vec2s("vertices"), b.real("y_min"), b.real("y_max")};
    block.points = at(b, [&] {
      geometry::validate(poly, dp, dim);
      return geometry::fill_polygon(poly, dp, dim);
    });
    block.lo = Vec3(1e300, poly.y_min, 1e300);
    block.hi = Vec3(-1e300, poly.y_max, -1e300);
    for (const auto& v : poly.vertices) {
      block.lo.x() = std::min(block.lo.x(), v.x());
      block.lo.z() = std::min(block.lo.z(), v.y());
      block.hi.x() = std::max(block.hi.x(), v.x());
      block.hi.z() = std::max(block.hi.z(), v.y());
    }
  }
  if (block.points.empty()) b.fail("shape", "this fluid block holds no particle at this dp");
  return block;
}

// A wall's particles, the physical surface they were made for (for their normals) and a short
// description of the shape for `seiche check`.
struct WallGeometry {
  std::vector<Vec3> points;
  geometry::WallSurface surface;
  std::string shape;
};

std::string fluid_side(bool inside) {
  return inside ? "fluid inside" : "fluid outside";
}

WallGeometry read_wall(const TableView& w, double dp, int dim, geometry::WallLayers l) {
  const std::string shape = w.string("shape");
  return at(w, [&]() -> WallGeometry {
    if (shape == "box") {
      const geometry::Box box{w.vec3("min"), w.vec3("max")};
      const bool open = w.boolean("open_top");
      return {geometry::box_walls(box, dp, dim, l, open), geometry::TankBoxSurface{box, open},
              fmt::format("box tank ({}, {} top)", fluid_side(true), open ? "open" : "closed")};
    }
    if (shape == "plane") {
      geometry::Plane plane{w.vec3("origin"), w.vec3("u"), w.vec3("v"), w.vec3("normal")};
      plane.extend_edges = w.string("edges") == "extended";
      return {geometry::plane_wall(plane, dp, dim, l), geometry::PlaneSurface{plane},
              plane.extend_edges
                  ? fmt::format("plane (edges extended by {} dp = {:g} m)", l.layers, l.layers * dp)
                  : std::string("plane (exact edges)")};
    }
    if (shape == "cylinder") {
      const geometry::Cylinder c{w.vec3("base"), w.real("radius"), w.real("height")};
      const bool bottom = w.boolean("bottom");
      return {geometry::cylinder_walls(c, dp, dim, l, bottom),
              geometry::TankCylinderSurface{c, bottom},
              fmt::format("cylinder tank ({}, open top, {} bottom)", fluid_side(true),
                          bottom ? "closed" : "open")};
    }
    if (shape == "solid_box") {
      const geometry::SolidBox solid{{w.vec3("min"), w.vec3("max")}};
      return {geometry::solid_box_walls(solid, dp, dim, l), geometry::SolidBoxSurface{solid},
              fmt::format("solid box ({}; particles inside the box)", fluid_side(false))};
    }
    if (shape == "solid_cylinder") {
      const geometry::SolidCylinder solid{{w.vec3("base"), w.real("radius"), w.real("height")},
                                          w.boolean("top"),
                                          w.boolean("bottom")};
      return {geometry::solid_cylinder_walls(solid, dp, dim, l),
              geometry::SolidCylinderSurface{solid},
              fmt::format("solid cylinder ({}; particles inside it; top {}, bottom {})",
                          fluid_side(false), solid.top ? "closed" : "open",
                          solid.bottom ? "closed" : "open")};
    }
    if (dim != 2) w.fail("shape", "a polyline wall is for 2D cases ([domain] dimensions = 2)");
    const geometry::Polyline line{w.vec2s("vertices"), w.boolean("closed")};
    return {geometry::polyline_walls(line, dp, dim, l), geometry::PolylineSurface{line},
            line.closed ? "closed polyline" : "polyline"};
  });
}

MotionType motion_of(const TableView& w) {
  const std::string m = w.string("motion");
  return m == "fixed"         ? MotionType::fixed
         : m == "oscillating" ? MotionType::oscillating
                              : MotionType::external;
}

bool inside_domain(const FluidParams& p, const Vec3& q) {
  for (int a = 0; a < 3; ++a) {
    if (p.dim == 2 && a == 1) continue;
    if (q[a] < p.domain_min[a] || q[a] > p.domain_max[a]) return false;
  }
  return true;
}

// Highest block top over (x, y) within `margin` of a footprint; -inf when none.
double water_top(const std::vector<Block>& blocks, const Vec3& q, double margin, int dim) {
  double top = -INFINITY;
  for (const auto& b : blocks) {
    const bool over = q.x() >= b.lo.x() - margin && q.x() <= b.hi.x() + margin &&
                      (dim == 2 || (q.y() >= b.lo.y() - margin && q.y() <= b.hi.y() + margin));
    if (over) top = std::max(top, b.hi.z());
  }
  return top;
}

int resolve_layers(const TableView& boundary, const FluidParams& p) {
  const long given = boundary.integer("layers");
  if (given > 0) return static_cast<int>(given);
  // Layer k lies (k + 1) dp from the first fluid layer: keep the layers within the support.
  const double support = kernel_support(make_kernel(p.kernel, p.dim, p.h));
  return std::max(1, static_cast<int>(std::ceil(support / p.dp - 1.0 - 1e-9)));
}

// Overlapping blocks would put two particles (twice the mass) where one belongs: the newest
// block must keep every particle at least dp/2 from the earlier blocks' (touching faces give dp).
void refuse_overlap(const std::vector<Block>& blocks, const TableView& newest, double dp) {
  const Block& b = blocks.back();
  for (std::size_t j = 0; j + 1 < blocks.size(); ++j) {
    const std::size_t apart = geometry::remove_near(b.points, blocks[j].points, 0.5 * dp).size();
    if (apart == b.points.size()) continue;
    newest.fail("shape", fmt::format("this fluid block overlaps fluid.blocks[{}] ({} of its {} "
                                     "particles lie inside it); make the blocks touch without "
                                     "overlapping, or merge them into one",
                                     j, b.points.size() - apart, b.points.size()));
  }
}

std::vector<Block> read_blocks(const TableView& fluid, double dp, int dim) {
  const auto tables = fluid.tables("blocks");
  if (tables.empty()) {
    fluid.fail("", "no [[fluid.blocks]]: add at least one block of fluid (shape = \"box\", ...)");
  }
  std::vector<Block> blocks;
  for (const auto& t : tables) {
    blocks.push_back(read_block(t, dp, dim));
    refuse_overlap(blocks, t, dp);
  }
  return blocks;
}

// Boundary particles of every wall, later walls without the points earlier walls already have.
std::vector<WallGeometry> read_walls(const TableView& fluid, const FluidParams& p,
                                     geometry::WallLayers layers) {
  std::vector<WallGeometry> walls;
  std::vector<Vec3> so_far;
  const double tol = geometry::merge_tolerance(p.dp, layers);
  for (const auto& w : fluid.table("boundary").tables("walls")) {
    WallGeometry g = read_wall(w, p.dp, p.dim, layers);
    if (!so_far.empty()) g.points = geometry::remove_near(std::move(g.points), so_far, tol);
    so_far.insert(so_far.end(), g.points.begin(), g.points.end());
    walls.push_back(std::move(g));
  }
  return walls;
}

// Whether q lies inside a solid obstacle (no fluid there).
bool in_solid(const std::vector<WallGeometry>& walls, const Vec3& q, int dim) {
  for (const auto& w : walls) {
    if (const auto* b = std::get_if<geometry::SolidBoxSurface>(&w.surface)) {
      if (geometry::inside(b->solid, q, dim)) return true;
    }
    if (const auto* c = std::get_if<geometry::SolidCylinderSurface>(&w.surface)) {
      if (geometry::inside(c->solid, q, dim)) return true;
    }
  }
  return false;
}

std::vector<Wall> make_walls(const TableView& fluid, const std::vector<WallGeometry>& geometry) {
  std::vector<Wall> walls;
  std::int64_t next_id = 0;
  const auto tables = fluid.table("boundary").tables("walls");
  for (std::size_t k = 0; k < tables.size(); ++k) {
    const TableView& w = tables[k];
    Wall wall;
    wall.name = w.string("name").empty() ? fmt::format("wall{}", k + 1) : w.string("name");
    wall.motion = motion_of(w);
    wall.first_id = next_id;
    wall.count = static_cast<std::int64_t>(geometry[k].points.size());
    wall.geometry = geometry[k].shape;
    if (wall.motion == MotionType::oscillating) {
      wall.driver = std::make_unique<OscillatingMotion>(w.vec3("amplitude"), w.real("frequency"));
    }
    next_id += wall.count;
    walls.push_back(std::move(wall));
  }
  return walls;
}

void add_fluid(const std::vector<Block>& blocks, const std::vector<WallGeometry>& walls,
               const std::vector<Vec3>& boundary, const FluidParams& p, const TaitEos& eos,
               const TableView& fluid, ParticleSet& ps) {
  const double g = p.gravity.norm();
  const double tol = geometry::clearance_factor * p.dp;
  auto id = static_cast<std::int64_t>(ps.size());
  const auto tables = fluid.tables("blocks");
  for (std::size_t k = 0; k < blocks.size(); ++k) {
    const std::vector<Vec3> points = boundary.empty()
                                         ? blocks[k].points
                                         : geometry::remove_near(blocks[k].points, boundary, tol);
    for (const auto& q : points) {
      if (in_solid(walls, q, p.dim)) continue;  // the core of a solid obstacle
      if (!inside_domain(p, q)) {
        tables[k].fail("shape", fmt::format("fluid at ({:g}, {:g}, {:g}) lies outside the "
                                            "[domain]; enlarge the domain or move the block",
                                            q.x(), q.y(), q.z()));
      }
      const double pressure = p.hydrostatic_start ? p.rho0 * g * (blocks[k].hi.z() - q.z()) : 0.0;
      ps.push(q.x(), q.y(), q.z(), eos.density(pressure), Kind::fluid, -1, id++);
    }
  }
}

// The normal and surface distance of every boundary particle, from its wall's surface.
void add_wall_geometry(const std::vector<WallGeometry>& walls, int dim, ParticleSet& ps) {
  std::size_t n = 0;
  for (const auto& w : walls) n += w.points.size();
  for (auto* a : {&ps.nx, &ps.ny, &ps.nz, &ps.wall_distance}) a->reserve(n);
  for (const auto& w : walls) {
    for (const auto& n : geometry::wall_normals(w.surface, w.points, dim)) {
      ps.nx.push_back(n.normal.x());
      ps.ny.push_back(n.normal.y());
      ps.nz.push_back(n.normal.z());
      ps.wall_distance.push_back(n.distance);
    }
  }
}

ProbeSpec read_probes(const TableView& root) {
  ProbeSpec s;
  const TableView t = root.table("probes");
  if (t.has("pressure")) s.pressure = t.vec3s("pressure");
  if (t.has("surface")) s.surface = t.vec2s("surface");
  s.min_kernel_sum = t.real("min_kernel_sum");
  s.surface_mode = surface_modes().value(t.string("surface_mode"));
  s.average_window = t.real("average_window");
  return s;
}

}  // namespace

FluidSetup build_fluid(const config::TableView& root) {
  const TableView fluid = root.table("fluid");
  if (!root.has_table("domain")) {
    fluid.fail("", "a fluid needs a [domain] section (min, max, dimensions)");
  }
  const int dim = static_cast<int>(root.table("domain").integer("dimensions"));
  const std::vector<Block> blocks = read_blocks(fluid, fluid.real("dp"), dim);
  double bottom = INFINITY, top = -INFINITY;
  for (const auto& b : blocks) {
    bottom = std::min(bottom, b.lo.z());
    top = std::max(top, b.hi.z());
  }
  FluidSetup s{.params = read_params(root, bottom, top)};
  const FluidParams& p = s.params;
  const TaitEos eos{p.rho0, p.c0, p.gamma};
  const geometry::WallLayers layers{resolve_layers(fluid.table("boundary"), p),
                                    fluid.table("boundary").boolean("staggered")};
  s.params.boundary.layers = layers.layers;
  s.params.boundary.staggered = layers.staggered;
  const auto walls = read_walls(fluid, p, layers);
  s.walls = make_walls(fluid, walls);
  s.particles.mass = p.rho0 * p.particle_volume();
  const double support = kernel_support(make_kernel(p.kernel, p.dim, p.h));
  std::vector<Vec3> all_boundary;
  for (std::size_t w = 0; w < walls.size(); ++w) {
    for (const auto& q : walls[w].points) {
      const double depth = std::max(0.0, water_top(blocks, q, support, dim) - q.z());
      const double pressure = p.hydrostatic_start ? p.rho0 * p.gravity.norm() * depth : 0.0;
      s.particles.push(q.x(), q.y(), q.z(), std::max(p.rho0, eos.density(pressure)), Kind::boundary,
                       static_cast<std::int32_t>(w), static_cast<std::int64_t>(s.particles.size()));
      all_boundary.push_back(q);
    }
  }
  // Normals only where the condition uses them (mDBC): DBC runs keep their 200 bytes/particle.
  if (p.boundary.condition == BoundaryCondition::mdbc) add_wall_geometry(walls, dim, s.particles);
  add_fluid(blocks, walls, all_boundary, p, eos, fluid, s.particles);
  s.probes = read_probes(root);
  return s;
}

}  // namespace seiche::sph
