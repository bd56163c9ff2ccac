#include "coupling/interface.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "core/stop_signal.hpp"
#include "fem/elements/element_kind.hpp"
#include "fem/surface.hpp"
#include "geometry/proximity.hpp"

namespace seiche::coupling {

namespace {

bool is_shell(const fem::Model& m, const fem::Face& f) {
  return fem::element_traits(m.mesh.kind[f.element]).mid_surface;
}

// The reference position of face point (s, t).
Vec3 face_x(const fem::Model& m, const fem::DofMap& dofs, const fem::Face& f, double s, double t,
            const Eigen::VectorXd& zero) {
  return fem::element_point(m, dofs, f.element, fem::face_natural(m, f, s, t), zero, zero).x;
}

// The length of the face through its centre along s (along t when `along_t`).
double centre_length(const fem::Model& m, const fem::DofMap& dofs, const fem::Face& f, bool along_t,
                     const Eigen::VectorXd& zero) {
  const auto at = [&](double c) {
    return along_t ? face_x(m, dofs, f, 0.0, c, zero) : face_x(m, dofs, f, c, 0.0, zero);
  };
  return (at(0.0) - at(-1.0)).norm() + (at(1.0) - at(0.0)).norm();
}

// Cell centres of n cells on [-1, 1]; `shifted`: half a cell on, the last on the edge at +1 (a
// staggered layer: the neighbouring face's cells start after its edge at -1).
std::vector<double> cell_centres(int n, bool shifted = false) {
  std::vector<double> c(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    c[static_cast<std::size_t>(i)] = -1.0 + (2.0 * i + (shifted ? 2.0 : 1.0)) / n;
  }
  return c;
}

int cells(double length, double dp) {
  return std::max(1, static_cast<int>(std::lround(length / dp)));
}

// 2D: which natural direction of the face runs along y (0: s, 1: t); refuses a face with none.
int y_direction(const fem::Model& m, const fem::DofMap& dofs, const fem::Face& f,
                const std::string& set, const Eigen::VectorXd& zero) {
  const Vec3 c = face_x(m, dofs, f, 0.0, 0.0, zero);
  const Vec3 gs = face_x(m, dofs, f, 1.0, 0.0, zero) - c;
  const Vec3 gt = face_x(m, dofs, f, 0.0, 1.0, zero) - c;
  for (const auto& [dir, g, other] : {std::tuple{0, gs, gt}, std::tuple{1, gt, gs}}) {
    if (std::abs(g.y()) > 0.999 * g.norm() && std::abs(other.y()) < 1e-6 * other.norm()) {
      return dir;
    }
  }
  throw core::InputError(fmt::format(
      "a 2D fluid couples with a strip in cylindrical bending: element {} of the wet face set "
      "\"{}\" has no edge along y (the 2D fluid's out-of-plane axis); mesh the strip with its "
      "width along y, one element across",
      f.element, set));
}

// The particles of one face: cell centres (one row at the centre line in 2D), L layers, every
// other one shifted by half a cell in the face's plane when `staggered`.
void add_face_particles(const fem::Model& m, const fem::DofMap& dofs, int k, const fem::Face& f,
                        double dp, const geometry::WallLayers& layers, int y_dir,
                        std::vector<Binding>& out) {
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(dofs.total);
  const auto along = [&](int dir, bool shifted) {
    return y_dir == dir
               ? std::vector<double>{0.0}
               : cell_centres(cells(centre_length(m, dofs, f, dir == 1, zero), dp), shifted);
  };
  const double width = y_dir < 0 ? 1.0 : centre_length(m, dofs, f, y_dir == 1, zero);
  for (int layer = 0; layer < layers.layers; ++layer) {
    const bool shifted = layers.staggered && layer % 2 == 1;
    for (double si : along(0, shifted)) {
      for (double ti : along(1, shifted)) {
        out.push_back({k, fem::face_natural(m, f, si, ti), (layer + 0.5) * dp, width});
      }
    }
  }
}

// Staggered layers: a face's shifted cells end on its edge at +1, which is the next face's edge
// at +1 where the faces' natural directions run against each other; one particle per place.
void drop_shared_edge_particles(const fem::Model& m, const fem::DofMap& dofs, Interface& in,
                                double dp) {
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(dofs.total);
  std::vector<Vec3> x;
  x.reserve(in.particles.size());
  for (const Binding& b : in.particles) x.push_back(place(m, dofs, in, b, zero).x);
  std::vector<Binding> kept;
  for (std::size_t i : geometry::distinct_points(x, 0.5 * dp)) kept.push_back(in.particles[i]);
  in.particles = std::move(kept);
}

// 2D: faces side by side across y would put two particles at one (x, z).
void refuse_overlapping_strips(const fem::Model& m, const fem::DofMap& dofs, const Interface& in,
                               const std::string& set, double dp) {
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(dofs.total);
  std::vector<Vec3> first_layer;
  for (const Binding& b : in.particles) {
    if (b.offset <= 0.5 * dp * (1.0 + 1e-12)) first_layer.push_back(place(m, dofs, in, b, zero).x);
  }
  const std::vector<Vec3> kept = geometry::remove_duplicates(first_layer, 0.5 * dp);
  if (kept.size() == first_layer.size()) return;
  // The first point dropped (kept holds the others in their order).
  std::size_t k = 0;
  while (k < kept.size() && kept[k] == first_layer[k]) ++k;
  throw core::InputError(fmt::format(
      "a 2D fluid couples with a strip one element across y: the wet face set \"{}\" has two "
      "elements at ({:g}, {:g}); mesh the strip with one element across its width",
      set, first_layer[k].x(), first_layer[k].z()));
}

}  // namespace

Interface make_interface(const fem::Model& m, const std::vector<fem::Face>& faces,
                         const std::string& set, double dp, geometry::WallLayers layers, int dim) {
  if (faces.empty()) {
    throw core::InputError(fmt::format("the wet face set \"{}\" holds no face", set));
  }
  const fem::DofMap dofs = fem::number_dofs(m);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(dofs.total);
  Interface in{.faces = faces, .dim = dim};
  for (std::size_t k = 0; k < faces.size(); ++k) {
    core::stop_point();
    const int y_dir = dim == 2 ? y_direction(m, dofs, faces[k], set, zero) : -1;
    add_face_particles(m, dofs, static_cast<int>(k), faces[k], dp, layers, y_dir, in.particles);
    for (const fem::FacePoint& p : fem::face_points(m, faces[k])) {
      in.points.push_back({{static_cast<int>(k), p.natural, 0.0}, p.area});
    }
  }
  if (dim == 2) refuse_overlapping_strips(m, dofs, in, set, dp);
  if (layers.staggered) drop_shared_edge_particles(m, dofs, in, dp);
  return in;
}

namespace {

// element_point: shells along the director (the wet side is `side`), bricks out of the face.
Placed placed(const fem::Model& m, const Interface& in, const fem::Face& f, const Binding& b,
              const fem::SurfacePoint& p) {
  const Vec3 n = is_shell(m, f) ? Vec3(f.side * p.normal) : p.normal;
  Placed out{p.x - b.offset * n, n};
  if (in.dim == 2) out.x.y() = 0.0, out.normal.y() = 0.0, out.normal.normalize();
  return out;
}

}  // namespace

Placed place(const fem::Model& m, const fem::DofMap& dofs, const Interface& in, const Binding& b,
             const Eigen::VectorXd& u) {
  const fem::Face& f = in.faces[static_cast<std::size_t>(b.face)];
  return placed(m, in, f, b, fem::element_point(m, dofs, f.element, b.natural, u, u));
}

Placed place(const fem::Model& m, const fem::DofMap& dofs, const Interface& in, const Binding& b,
             const Eigen::VectorXd& u, const std::vector<Vec3>& directors) {
  const fem::Face& f = in.faces[static_cast<std::size_t>(b.face)];
  return placed(m, in, f, b, fem::element_point(m, dofs, f.element, b.natural, u, u, directors));
}

geometry::SampledSurface sampled_surface(const fem::Model& m, const fem::DofMap& dofs,
                                         const Interface& in, const std::string& description) {
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(dofs.total);
  geometry::SampledSurface s{.description = description};
  for (const Binding& b : in.particles) {
    const Placed p = place(m, dofs, in, b, zero);
    s.particles.push_back(p.x);
    s.normal.push_back(p.normal);
    s.foot.push_back(p.x + b.offset * p.normal);
  }
  return s;
}

}  // namespace seiche::coupling
