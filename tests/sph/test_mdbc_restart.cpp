// Restart under mDBC is a test (docs/architecture.md, "Tests"): run to N steps, snapshot, continue
// in a fresh solver of the same case to 2N, compare with a continuous 2N run — bitwise. The
// snapshot is stripped of the wall normals first, as a checkpoint file holds none
// (sph/fluid_checkpoint.cpp writes x..rho, kind, wall, id): FluidSolver::restore rebuilds them from
// the case (by boundary id, oriented by the walls' motion at the restored time). A sloshing tank
// with an oscillating wall and a solid obstacle, so that moving walls and corner normals are
// exercised.
#include <gtest/gtest.h>

#include <string>

#include "fluid_case.hpp"

using namespace seiche;
using namespace seiche::sph;

namespace {

const std::string kCase = R"(
[domain]
dimensions = 2
min = [-0.1, 0.0, -0.1]
max = [0.7, 0.0, 0.5]
[fluid]
dp = 0.02
[fluid.boundary]
condition = "mdbc"
[[fluid.blocks]]
shape = "box"
min = [0.0, 0.0, 0.0]
max = [0.4, 0.0, 0.2]
[[fluid.boundary.walls]]
name = "tank"
shape = "box"
min = [0.0, 0.0, 0.0]
max = [0.6, 0.0, 0.4]
motion = "oscillating"
amplitude = [0.01, 0.0, 0.0]
frequency = 2.0
[[fluid.boundary.walls]]
name = "block"
shape = "solid_box"
min = [0.48, 0.0, 0.0]
max = [0.54, 0.0, 0.06]
)";

void steps(FluidSolver& s, int n) {
  for (int i = 0; i < n; ++i) s.step();
}

}  // namespace

TEST(MdbcRestart, FromACheckpointWithoutNormalsEqualsContinuous) {
  const int n = 60;
  auto continuous = test::make_case(kCase);
  steps(*continuous.solver, 2 * n);

  auto first = test::make_case(kCase);
  steps(*first.solver, n);
  SolverSnapshot snap = first.solver->snapshot();
  ASSERT_TRUE(snap.particles.has_wall_geometry());
  for (auto* a : {&snap.particles.nx, &snap.particles.ny, &snap.particles.nz,
                  &snap.particles.wall_distance}) {
    a->clear();  // what a checkpoint file brings back
  }
  auto resumed = test::make_case(kCase);
  resumed.solver->restore(std::move(snap));
  ASSERT_TRUE(resumed.solver->particles().has_wall_geometry());
  steps(*resumed.solver, n);

  const ParticleSet& a = continuous.solver->particles();
  const ParticleSet& b = resumed.solver->particles();
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(continuous.solver->time(), resumed.solver->time());
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a.id[i], b.id[i]) << i;
    EXPECT_EQ(a.x[i], b.x[i]) << "id " << a.id[i];
    EXPECT_EQ(a.z[i], b.z[i]) << "id " << a.id[i];
    EXPECT_EQ(a.vx[i], b.vx[i]) << "id " << a.id[i];
    EXPECT_EQ(a.rho[i], b.rho[i]) << "id " << a.id[i];
  }
  EXPECT_EQ(a.nx, b.nx);
  EXPECT_EQ(a.nz, b.nz);
  EXPECT_EQ(a.wall_distance, b.wall_distance);
}
