// The one time loop (app/time_loop.hpp) over test participants whose exact answers are known:
// a participant takes the same steps with another beside it as alone; the checkpoint schedule,
// a restart from a checkpoint (bitwise the continuous run), a failure that keeps the last good
// state (a checkpoint of it, named in the error) and one that does not (the newest checkpoint
// named), and the envelope's refusals (another kind of run, an older format).
#include <gtest/gtest.h>

#include <cmath>

#include "../io/temp_folder.hpp"
#include "app/time_loop.hpp"
#include "core/error.hpp"
#include "io/checkpoint_store.hpp"

namespace fs = std::filesystem;
using namespace seiche;

namespace {

// x' = -x + sin(t) by explicit Euler with a fixed step h, landing exactly on each target; it
// fails (NumericalError) on step `fail_at` and keeps its state when `keeps_state`.
class EulerParticipant : public run::Participant {
 public:
  EulerParticipant(std::string name, double h, double end)
      : name_(std::move(name)), h_(h), end_(end) {}

  std::string name() const override { return name_; }
  double time() const override { return t_; }
  long step_count() const override { return step_; }
  double end_time() const override { return end_; }
  bool finished() const override { return t_ == end_; }  // landed exactly on it
  double max_step() const override { return h_; }
  void start() override { times.push_back(t_); }
  run::StepReport advance(double target) override {
    if (step_ + 1 == fail_at) throw core::NumericalError(name_ + ": step failed");
    const double dt = std::min(h_, target - t_);
    x_ += dt * (-x_ + std::sin(t_));
    t_ = t_ + h_ >= target ? target : t_ + h_;
    ++step_;
    return {.dt = dt, .particle_steps = 1.0};
  }
  void write_outputs(bool force) override {
    if (force && !times.empty() && times.back() == t_) return;
    times.push_back(t_);
  }
  void finish() override { write_outputs(true); }
  run::FailureReport failure(const core::NumericalError&) override {
    return {.state_is_last_good = keeps_state,
            .written = "; nothing written",
            .state = "step " + std::to_string(step_),
            .advice = "--restart latest"};
  }
  std::string progress_tail() const override { return "x " + std::to_string(x_); }
  std::unique_ptr<run::SavedState> save() const override {
    auto saved = std::make_unique<Saved>();
    saved->t = t_, saved->x = x_, saved->step = step_;
    return saved;
  }
  void restore(const run::SavedState& s) override {
    const auto& saved = dynamic_cast<const Saved&>(s);
    t_ = saved.t, x_ = saved.x, step_ = saved.step;
  }
  void write_checkpoint(io::CheckpointWriter& w, const std::string& group) const override {
    w.write(group + "t", t_);
    w.write(group + "x", x_);
    w.write(group + "step", static_cast<std::int64_t>(step_));
  }
  void read_checkpoint(const io::CheckpointReader& r, const std::string& group) override {
    t_ = r.real(group + "t");
    x_ = r.real(group + "x");
    step_ = static_cast<long>(r.integer(group + "step"));
  }

  double x() const { return x_; }
  std::vector<double> times;  // of the outputs written
  long fail_at = -1;
  bool keeps_state = true;

 private:
  struct Saved : run::SavedState {
    double t = 0.0, x = 0.0;
    long step = 0;
  };
  std::string name_;
  double h_, end_;
  double t_ = 0.0, x_ = 1.0;
  long step_ = 0;
};

class TimeLoopTest : public test::TempFolder {
 protected:
  app::LoopSettings settings(double interval) const {
    return {.dir = dir_,
            .progress_interval = 1e9,
            .checkpoint = {.interval = interval, .wall_interval = 0.0, .keep = 10, .at_end = true},
            .envelope = {.resolved_case = "[run]\n", .input_files = ""}};
  }
};

TEST_F(TimeLoopTest, EachParticipantTakesItsSoloStepsAndLandsOnItsEnd) {
  EulerParticipant alone("fluid", 0.03, 1.0);
  app::TimeLoop(std::vector<run::Participant*>{&alone}, settings(0.0)).run();

  EulerParticipant a("fluid", 0.03, 1.0), b("structure", 0.07, 0.5);
  app::TimeLoop loop({&a, &b}, settings(0.0));
  loop.start();
  const app::RunTotals totals = loop.run();
  EXPECT_EQ(a.time(), 1.0);  // exactly: the last step is capped at the end
  EXPECT_EQ(b.time(), 0.5);
  EXPECT_EQ(a.x(), alone.x());    // bitwise: the other participant changes nothing of its steps
  EXPECT_EQ(a.step_count(), 34);  // ceil(1 / 0.03)
  EXPECT_EQ(b.step_count(), 8);   // ceil(0.5 / 0.07)
  EXPECT_EQ(totals.steps, 34);    // the primary's
  EXPECT_EQ(totals.simulated, 1.0);
  EXPECT_FALSE(totals.interrupted);
}

TEST_F(TimeLoopTest, RestartFromACheckpointEqualsTheContinuousRun) {
  EulerParticipant continuous("fluid", 0.03, 1.0);
  app::TimeLoop first({&continuous}, settings(0.25));
  first.start();
  first.run();
  const std::vector<fs::path> saved = io::CheckpointStore::list(dir_);
  ASSERT_GE(saved.size(), 3u);  // the first steps past 0.25, 0.5, 0.75 and the end
  const io::CheckpointReader r(saved[1]);
  const app::Envelope e = app::read_envelope(r);
  EXPECT_EQ(e.participants, std::vector<std::string>{"fluid"});
  EXPECT_EQ(e.resolved_case, "[run]\n");
  EXPECT_NO_THROW(app::check_participants(e, {"fluid"}, saved[1]));

  EulerParticipant resumed("fluid", 0.03, 1.0);
  app::TimeLoop second({&resumed}, settings(0.25));
  second.resume(r);
  EXPECT_NEAR(resumed.time(), 0.51, 1e-12);
  second.run();
  EXPECT_EQ(resumed.x(), continuous.x());
  EXPECT_EQ(resumed.step_count(), continuous.step_count());
}

TEST_F(TimeLoopTest, AFailureThatKeepsTheLastGoodStateCheckpointsIt) {
  EulerParticipant p("structure", 0.1, 1.0);
  p.fail_at = 5;
  app::TimeLoop loop({&p}, settings(0.0));
  loop.start();
  try {
    loop.run();
    FAIL() << "no error";
  } catch (const core::NumericalError& e) {
    const std::string what = e.what();
    EXPECT_NE(
        what.find("structure: step failed; nothing written; the last converged state (step 4)"),
        std::string::npos)
        << what;
    const std::vector<fs::path> saved = io::CheckpointStore::list(dir_);
    ASSERT_EQ(saved.size(), 1u);
    EXPECT_NE(what.find(saved.front().string() + ": continue from it with --restart latest"),
              std::string::npos)
        << what;
    EXPECT_NEAR(io::CheckpointReader(saved.front()).real("structure/t"), 0.4, 1e-12);
  }
  EXPECT_EQ(p.times.back(), p.time());  // its last good state framed after the checkpoint
}

TEST_F(TimeLoopTest, AFailureThatLosesTheStateNamesTheNewestCheckpoint) {
  EulerParticipant p("fluid", 0.1, 1.0);
  p.fail_at = 8;
  p.keeps_state = false;
  app::TimeLoop loop({&p}, settings(0.3));
  loop.start();
  try {
    loop.run();
    FAIL() << "no error";
  } catch (const core::NumericalError& e) {
    const std::vector<fs::path> saved = io::CheckpointStore::list(dir_);
    ASSERT_EQ(saved.size(), 2u);  // at t = 0.3 and 0.6, none of the failed state
    EXPECT_NE(std::string(e.what()).find("the last good checkpoint is " + saved.back().string()),
              std::string::npos)
        << e.what();
  }
}

TEST_F(TimeLoopTest, ACheckpointOfOtherParticipantsOrAnOlderFormatIsRefused) {
  EulerParticipant p("fluid", 0.1, 0.2);
  app::TimeLoop loop({&p}, settings(0.0));
  loop.start();
  loop.run();
  const fs::path path = io::CheckpointStore::list(dir_).back();
  const app::Envelope e = app::read_envelope(io::CheckpointReader(path));
  try {
    app::check_participants(e, {"structure"}, path);
    FAIL() << "no error";
  } catch (const core::InputError& err) {
    EXPECT_NE(std::string(err.what()).find("holds no structure state"), std::string::npos);
  }
  EXPECT_THROW(app::check_participants(e, {"fluid", "structure"}, path), core::InputError);

  const fs::path old = dir_ / "old.h5";
  {
    io::CheckpointWriter w(old);
    w.attribute("format", "seiche checkpoint 3");
    w.commit();
  }
  try {
    app::read_envelope(io::CheckpointReader(old));
    FAIL() << "no error";
  } catch (const core::InputError& err) {
    EXPECT_NE(std::string(err.what()).find("written by an older seiche"), std::string::npos)
        << err.what();
  }
}

}  // namespace
