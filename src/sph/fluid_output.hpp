#pragma once
// ParaView frames of the fluid solver: fluid/fluid_NNNNNN.vtp and boundary/boundary_NNNNNN.vtp
// with fluid.pvd and boundary.pvd rewritten after every frame. Fields: velocity [m/s],
// pressure [Pa, gauge], density [kg/m^3], id, type (0 fluid, 1 boundary), wall (boundary).
#include <filesystem>
#include <vector>

#include "io/pvd_series.hpp"
#include "sph/eos_tait.hpp"
#include "sph/particles.hpp"

namespace seiche::sph {

class FluidOutput {
 public:
  FluidOutput(const std::filesystem::path& dir, bool boundary_frames);
  void frame(const ParticleSet& ps, const TaitEos& eos, double t);
  // The given particles only (e.g. those with non-finite values) to `path`.
  static void write_subset(const std::filesystem::path& path, const ParticleSet& ps,
                           const TaitEos& eos, const std::vector<std::size_t>& indices,
                           double t);
  // Continues a series after a restart: the frames written before the checkpoint, at these
  // times, stay listed; later ones are dropped from the .pvd and overwritten as the run goes on.
  void resume(const std::vector<double>& frame_times);
  int frames() const { return static_cast<int>(frame_times_.size()); }
  const std::vector<double>& frame_times() const { return frame_times_; }

 private:
  static std::string frame_file(const char* stream, int index);
  std::filesystem::path dir_;
  bool boundary_frames_;
  io::PvdSeries fluid_pvd_;
  io::PvdSeries boundary_pvd_;
  std::vector<double> frame_times_;
};

}  // namespace seiche::sph
