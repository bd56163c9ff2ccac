#pragma once
// The series the incremental structural analyses (Newmark loops, the nonlinear static path)
// write: structure.pvd with its structure_NNNNNN.vtu frames, a history CSV
// (structure_energy.csv, structure_load_displacement.csv) and the probe-node CSV
// structure_nodes.csv, new or continued after a restart from the run::OutputRecord of its
// checkpoint (later frames dropped from the .pvd, later CSV rows cut).
#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "fem/output.hpp"
#include "fem/structure_response.hpp"
#include "fem/structure_setup.hpp"
#include "io/csv_writer.hpp"
#include "run/output_record.hpp"

namespace seiche::fem {

class StructureOutputs {
 public:
  // Opens the series (`resume`: continued after what it counted; null: new). `response`, when
  // given (nonlinear analyses), gives the frames the stresses of the committed material history
  // and the material state arrays (StructureWriter::write). Throws InputError when `resume` has
  // no record of a CSV file.
  StructureOutputs(const StructureSetup& setup, const std::string& history_file,
                   const std::vector<std::string>& history_columns, StructureResponse* response,
                   const run::OutputRecord* resume);

  // One row of the history CSV and the probe row of u at (frame) time t.
  void rows(const std::vector<double>& history, double t, const Eigen::VectorXd& u);
  // A frame of u at time t, unless the last frame is at that time.
  void frame(const Eigen::VectorXd& u, double t);
  int frames() const { return writer_.frames(); }
  // The frames and rows written so far (a checkpoint's record).
  run::OutputRecord record() const;

 private:
  const StructureSetup& setup_;
  StructureResponse* response_;
  StructureWriter writer_;
  std::unique_ptr<io::CsvWriter> history_, nodes_;
};

}  // namespace seiche::fem
