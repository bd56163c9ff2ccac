// The fluid run's checkpoint file (app/run_checkpoint.hpp; the structure's checkpoints are the
// one time loop's, tests/integration/test_time_loop.cpp and tests/fem/test_structure_*.cpp): the
// run's counters and envelope read back; a file of the earlier format 1 still reads; an unknown
// format is refused naming the ones this reader takes.
#include <gtest/gtest.h>

#include "../io/temp_folder.hpp"
#include "app/run_checkpoint.hpp"
#include "core/error.hpp"
#include "io/checkpoint_file.hpp"

namespace fs = std::filesystem;
using namespace seiche;

namespace {

class RunCheckpointFile : public test::TempFolder {};

}  // namespace

TEST_F(RunCheckpointFile, CountersAndEnvelopeRoundTrip) {
  app::RunCheckpoint c{.resolved_case = "[fluid]\n", .input_files = "mesh.msh 12 abc"};
  c.counters.next_checkpoint = 0.02;
  c.counters.frame_times = {0.0, 0.01};
  c.counters.csv_rows = {{"energies.csv", 3}};
  app::write_checkpoint(dir_ / "c.h5", c);
  const app::RunCheckpoint r = app::read_checkpoint(dir_ / "c.h5");
  EXPECT_FALSE(r.fluid);
  EXPECT_EQ(r.counters.next_checkpoint, 0.02);
  EXPECT_EQ(r.counters.frame_times, c.counters.frame_times);
  EXPECT_EQ(r.counters.csv_rows, c.counters.csv_rows);
  EXPECT_EQ(r.resolved_case, c.resolved_case);
  EXPECT_EQ(r.input_files, c.input_files);
  EXPECT_EQ(r.version, app::code_version());
}

// A checkpoint as format 1 wrote it (the datasets of write_checkpoint then; a linear transient).
TEST_F(RunCheckpointFile, FormatOneStillReads) {
  {
    io::CheckpointWriter w(dir_ / "v1.h5");
    w.attribute("format", "seiche checkpoint 1");
    w.attribute("seiche_version", "0.1.0 (git old)");
    w.attribute("case", "[structure]\n");
    for (const char* name : {"structure/u", "structure/v", "structure/a"}) {
      w.write(name, std::vector<double>{1.0, 2.0, 3.0});
    }
    w.write("structure/f", std::vector<double>{});
    w.write("structure/time", 0.5);
    w.write("structure/step", std::int64_t{50});
    for (const char* name : {"run/next_frame", "run/next_row", "run/last_frame", "run/last_row",
                             "run/next_checkpoint", "run/dt", "run/dt_min", "run/dt_max"}) {
      w.write(name, 0.0);
    }
    w.write("run/frame_times", std::vector<double>{0.0, 0.25, 0.5});
    w.attribute("csv_files", "structure_energy.csv");
    w.write("run/csv_rows", std::vector<std::int64_t>{51});
    w.commit();
  }
  const app::RunCheckpoint r = app::read_checkpoint(dir_ / "v1.h5");
  EXPECT_FALSE(r.fluid);
  EXPECT_EQ(r.counters.csv_rows.at("structure_energy.csv"), 51);
  EXPECT_EQ(r.version, "0.1.0 (git old)");
}

TEST_F(RunCheckpointFile, UnknownFormatIsRefusedNamingTheReadableOnes) {
  {
    io::CheckpointWriter w(dir_ / "v9.h5");
    w.attribute("format", "seiche checkpoint 9");
    w.commit();
  }
  try {
    app::read_checkpoint(dir_ / "v9.h5");
    FAIL() << "format 9 read";
  } catch (const core::InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("\"seiche checkpoint 9\""), std::string::npos) << what;
    EXPECT_NE(what.find("\"seiche checkpoint 1\" to \"seiche checkpoint 3\""), std::string::npos)
        << what;
  }
}
