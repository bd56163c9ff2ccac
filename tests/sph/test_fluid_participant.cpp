// The fluid as a participant of the time loop (sph/fluid_participant.hpp):
// - a step toward a target lands on it exactly (the time is the target itself), for every
//   integrator; without a target every number is as before (bitwise);
// - a step shortened to land does not leak into later steps: after it the run takes CFL steps
//   again and stays with an unshortened run (Verlet's history restarts, see verlet.cpp);
// - save() / restore() in memory and a checkpoint continue a run bitwise;
// - a checkpoint of another case is refused before any output file exists;
// - a failure writes the offending particles and says how to continue.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "../io/temp_folder.hpp"
#include "core/error.hpp"
#include "fluid_case.hpp"
#include "sph/fluid_participant.hpp"

using namespace seiche;
using namespace seiche::sph;
namespace fs = std::filesystem;

namespace {

std::string small_dambreak(const std::string& extra, double dp = 0.02) {
  return sph::test::small_dambreak_2d(dp, extra,
                                      "[probes]\npressure = [[0.59, 0.0, 0.02]]\n"
                                      "surface = [[0.1, 0.0]]\n");
}

constexpr FluidRunSpec spec{
    .t_end = 0.05, .frame_interval = 0.01, .csv_interval = 0.002, .boundary_frames = true};

std::unique_ptr<FluidParticipant> participant(const std::string& toml, const fs::path& dir,
                                              FluidRunSpec s = spec) {
  static const config::Schema schema = fluid_schema();
  const config::Document doc = config::Document::parse(toml, "test.toml", schema);
  return std::make_unique<FluidParticipant>(build_fluid(read_fluid_spec(doc.root())), s, dir);
}

void expect_identical(const ParticleSet& a, const ParticleSet& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a.id[i], b.id[i]);
    for (const auto& [p, q] :
         {std::pair{&a.x, &b.x}, {&a.z, &b.z}, {&a.vx, &b.vx}, {&a.vz, &b.vz}, {&a.rho, &b.rho}}) {
      ASSERT_EQ((*p)[i], (*q)[i]) << "particle " << a.id[i];
    }
  }
}

const char* const integrators[] = {
    "[fluid.time]\nintegrator = \"symplectic\"",
    "[fluid.time]\nintegrator = \"predictor_corrector\"",
    "[fluid.time]\nintegrator = \"verlet\"\n[fluid.viscosity]\nmodel = \"lo_shao\"\n"
    "turbulence = \"sps\"",
    "[fluid.time]\nintegrator = \"verlet\"\nverlet_steps = 1000"};

class Landing : public ::testing::TestWithParam<const char*> {};
class Participant : public seiche::test::TempFolder {};

}  // namespace

// Reference: the target itself (0.0123 s, not a multiple of any step), exactly.
TEST_P(Landing, StepsLandExactlyOnTheTarget) {
  auto c = sph::test::make_case(small_dambreak(GetParam()));
  FluidSolver& s = *c.solver;
  StepInfo info;
  while (s.time() < 0.0123) info = s.step(0.0123);
  EXPECT_EQ(s.time(), 0.0123);
  EXPECT_TRUE(info.landed);
  EXPECT_LT(info.dt, info.dt_cfl);
  while (s.time() < 0.02) info = s.step(0.02);
  EXPECT_EQ(s.time(), 0.02);
}

// Reference: step() as it was (no target): a distant target changes no number.
TEST_P(Landing, WithoutTargetEveryNumberIsAsBefore) {
  auto a = sph::test::make_case(small_dambreak(GetParam()));
  auto b = sph::test::make_case(small_dambreak(GetParam()));
  for (int k = 0; k < 60; ++k) {
    const StepInfo ia = a.solver->step();
    const StepInfo ib = b.solver->step(1e6);
    ASSERT_EQ(ia.dt, ib.dt);
    ASSERT_FALSE(ib.landed);
  }
  EXPECT_EQ(a.solver->time(), b.solver->time());
  expect_identical(a.solver->particles(), b.solver->particles());
}

// A step shortened to land (to 0.3 of its CFL step) is followed by CFL steps again: the step
// after it within 2% of an unshortened run's, and both land on the later target.
TEST_P(Landing, CflStepsFollowAShortenedStep) {
  auto a = sph::test::make_case(small_dambreak(GetParam()));
  auto b = sph::test::make_case(small_dambreak(GetParam()));
  for (int k = 0; k < 40; ++k) a.solver->step(), b.solver->step();
  const double t1 = b.solver->time() + 0.3 * b.solver->next_dt_estimate();
  const StepInfo landing = b.solver->step(t1);
  ASSERT_TRUE(landing.landed);
  ASSERT_EQ(b.solver->time(), t1);
  const StepInfo after = b.solver->step(1.0);
  const StepInfo reference = a.solver->step(1.0);
  EXPECT_FALSE(after.landed);
  EXPECT_NEAR(after.dt / reference.dt, 1.0, 0.02);
  const double t2 = t1 + 20 * reference.dt;
  while (b.solver->time() < t2) b.solver->step(t2);
  EXPECT_EQ(b.solver->time(), t2);
}

// Reference: free fall, v = g t exactly (every particle accelerates at g: no pressure at rho0,
// no relative velocity, no density diffusion), for any sequence of steps whose history is
// consistent. A shortened step among them must keep it so: a Verlet v^{n-1} kept from a short
// step ago would be off by (dt - dt_short) g, 0.7 dt g here (1e-2 of v, the tolerance 1e-10).
TEST_P(Landing, ShortenedStepDoesNotLeakIntoLaterSteps) {
  auto c = sph::test::make_case(fmt::format(R"(
[domain]
dimensions = 2
min = [-1.0, 0.0, -1.0]
max = [1.0, 0.0, 1.0]
[fluid]
dp = 0.02
h_coef = 1.5
initial_pressure = "zero"
[fluid.density_diffusion]
model = "none"
{}
[[fluid.blocks]]
shape = "box"
min = [0.0, 0.0, 0.5]
max = [0.2, 0.0, 0.7]
)",
                                            GetParam()));
  FluidSolver& s = *c.solver;
  const double g = s.params().gravity.z();
  const ParticleSet& ps = s.particles();
  ASSERT_GT(ps.size(), 0u);
  const auto expect_free_fall = [&] {
    for (std::size_t i = 0; i < ps.size(); ++i) {
      ASSERT_NEAR(ps.vz[i], g * s.time(), 1e-10 * std::abs(g * s.time()))
          << "particle " << ps.id[i] << " after step " << s.step_count();
    }
  };
  for (int k = 0; k < 40; ++k) s.step();
  const double t1 = s.time() + 0.3 * s.next_dt_estimate();
  while (s.time() < t1) s.step(t1);
  const double t2 = t1 + 20.5 * s.next_dt_estimate();  // ends with a shortened step too
  while (s.time() < t2) {
    s.step(t2);
    expect_free_fall();
  }
}

INSTANTIATE_TEST_SUITE_P(Integrators, Landing, ::testing::ValuesIn(integrators));

// A fixed dt whose sum misses the target by rounding lands on it without a sliver step:
// 0.01 s of steps of 1e-4 s is 100 steps.
TEST(LandingFixedStep, RoundingLeavesNoSliverStep) {
  auto c = sph::test::make_case(small_dambreak("[fluid.time]\ndt_fixed = 1e-4"));
  int steps = 0;
  while (c.solver->time() < 0.01) c.solver->step(0.01), ++steps;
  EXPECT_EQ(steps, 100);
  EXPECT_EQ(c.solver->time(), 0.01);
}

// Reference: the state saved at step 10, advanced 15 steps; restore() and the same 15 steps
// give it again bit for bit (with a landing among them), for every integrator.
TEST_F(Participant, SaveAndRestoreContinueBitwise) {
  for (const char* variant : integrators) {
    auto p = participant(small_dambreak(variant), dir_);
    for (int k = 0; k < 10; ++k) p->advance(p->end_time());
    const auto saved = p->save();
    const double t1 = p->time() + 0.5 * p->max_step();
    const auto advance = [&] {
      p->advance(t1);
      for (int k = 0; k < 14; ++k) p->advance(p->end_time());
    };
    advance();
    const ParticleSet first = p->solver().particles();
    const double t = p->time(), dt = p->max_step();
    p->restore(*saved);
    EXPECT_EQ(p->step_count(), 10);
    advance();
    EXPECT_EQ(p->time(), t) << variant;
    EXPECT_EQ(p->max_step(), dt) << variant;
    expect_identical(first, p->solver().particles());
  }
}

// Reference: the max_step() of the case's fixed dt, else the CFL step of the last step (before
// the first: the initial limit).
TEST_F(Participant, MaxStepIsTheLastCflStep) {
  auto p = participant(small_dambreak(""), dir_);
  EXPECT_EQ(p->max_step(), p->solver().initial_dt_limit());
  const double target = p->time() + 1e-6;
  const run::StepReport r = p->advance(target);
  EXPECT_EQ(r.dt, 1e-6);
  EXPECT_GT(p->max_step(), 1e-5);  // the CFL step, not the shortened one
  auto fixed = participant(small_dambreak("[fluid.time]\ndt_fixed = 2e-5"), dir_);
  EXPECT_EQ(fixed->max_step(), 2e-5);
}

// Reference: an uninterrupted run to t_end. A checkpoint at step 40, read back by a new
// participant in the same folder, gives the same CSV histories and frames, byte for byte.
TEST_F(Participant, CheckpointContinuesBitwise) {
  const std::string toml = small_dambreak("[fluid.time]\nintegrator = \"verlet\"");
  auto p = participant(toml, dir_);
  p->start();
  for (int k = 0; k < 40; ++k) p->advance(p->end_time()), p->write_outputs(false);
  {
    io::CheckpointWriter w(dir_ / "c.h5");
    p->write_checkpoint(w, "fluid/");
    w.commit();
  }
  while (!p->finished()) p->advance(p->end_time()), p->write_outputs(false);
  p->finish();
  EXPECT_EQ(p->time(), spec.t_end);
  std::map<std::string, std::string> whole;
  for (const char* f : {"energies.csv", "probes_pressure.csv", "probes_surface.csv", "fluid.pvd",
                        "fluid/fluid_000005.vtp", "boundary.pvd"}) {
    whole[f] = seiche::test::slurp(dir_ / f);
  }
  fs::remove(dir_ / "fluid/fluid_000005.vtp");
  auto q = participant(toml, dir_);
  q->read_checkpoint(io::CheckpointReader(dir_ / "c.h5"), "fluid/");
  EXPECT_EQ(q->step_count(), 40);
  while (!q->finished()) q->advance(q->end_time()), q->write_outputs(false);
  q->finish();
  for (const auto& [f, text] : whole) EXPECT_EQ(seiche::test::slurp(dir_ / f), text) << f;
}

TEST_F(Participant, CheckpointOfAnotherCaseIsRefusedBeforeAnyOutput) {
  const fs::path run = dir_ / "run", other = dir_ / "other";
  fs::create_directories(run);
  auto p = participant(small_dambreak(""), run);
  p->start();
  p->advance(p->end_time());
  {
    io::CheckpointWriter w(dir_ / "c.h5");
    p->write_checkpoint(w, "fluid/");
    w.commit();
  }
  auto q = participant(small_dambreak("", 0.025), other);
  try {
    q->read_checkpoint(io::CheckpointReader(dir_ / "c.h5"), "fluid/");
    FAIL() << "expected an InputError";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("does not fit this case"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(other));
  EXPECT_THROW(q->read_checkpoint(io::CheckpointReader(dir_ / "c.h5"), "structure/"),
               core::InputError);
}

TEST_F(Participant, FailureWritesTheOffendingParticles) {
  auto p = participant(small_dambreak(""), dir_);
  p->start();
  p->advance(p->end_time());
  auto& ps = const_cast<ParticleSet&>(p->solver().particles());
  ps.vx[ps.size() - 1] = std::nan("");
  try {
    p->advance(p->end_time());
    FAIL() << "expected a NumericalError";
  } catch (const core::NumericalError& e) {
    const run::FailureReport r = p->failure(e);
    EXPECT_FALSE(r.state_is_last_good);
    EXPECT_NE(r.written.find("error_particles.vtp"), std::string::npos) << r.written;
    EXPECT_EQ(r.advice, "--restart latest --set fluid.time.cfl=<lower>");
    EXPECT_TRUE(fs::is_regular_file(dir_ / "error_particles.vtp"));
  }
}
