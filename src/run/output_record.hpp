#pragma once
// What a participant has written of its outputs so far — the times of its frames and the rows
// of each CSV history — as its checkpoint group keeps it, so that a restart continues every
// series exactly (later .pvd entries dropped, later CSV rows cut).
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "io/checkpoint_file.hpp"
#include "io/csv_writer.hpp"

namespace seiche::run {

struct OutputRecord {
  std::vector<double> frame_times;
  std::map<std::string, std::int64_t> csv_rows;  // by CSV file name

  // Datasets `group`frame_times, `group`csv_rows and `group`csv_names (the names, one a line).
  void write(io::CheckpointWriter& w, const std::string& group) const;
  // Throws InputError when they are missing or do not match (damaged file).
  static OutputRecord read(const io::CheckpointReader& r, const std::string& group);
  // Records the rows written so far to `csv` (by its file name).
  void count(const io::CsvWriter& csv);
};

// A CSV history of a participant: new (`resume` null), or continued after the rows `resume`
// counted for that file name. Throws InputError when the record does not know the file.
std::unique_ptr<io::CsvWriter> open_history(const std::filesystem::path& path,
                                            const std::vector<std::string>& columns,
                                            const OutputRecord* resume);

}  // namespace seiche::run
