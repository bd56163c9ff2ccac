#include "run/output_record.hpp"

#include "core/error.hpp"
#include "core/strings.hpp"

namespace seiche::run {

void OutputRecord::write(io::CheckpointWriter& w, const std::string& group) const {
  std::vector<std::string> names;
  std::vector<std::int64_t> rows;
  for (const auto& [name, n] : csv_rows) names.push_back(name), rows.push_back(n);
  const std::string text = core::join(names, "\n");
  w.write(group + "frame_times", frame_times);
  w.write(group + "csv_rows", rows);
  w.write(group + "csv_names",
          std::span(reinterpret_cast<const std::uint8_t*>(text.data()), text.size()));
}

OutputRecord OutputRecord::read(const io::CheckpointReader& r, const std::string& group) {
  OutputRecord out;
  out.frame_times = r.doubles(group + "frame_times");
  const std::vector<std::uint8_t> bytes = r.uint8s(group + "csv_names");
  const std::vector<std::string> names =
      bytes.empty() ? std::vector<std::string>{}
                    : core::split(std::string(bytes.begin(), bytes.end()), '\n');
  const std::vector<std::int64_t> rows = r.int64s(group + "csv_rows");
  if (names.size() != rows.size()) {
    throw core::InputError(r.path().string() + ": " + group +
                           "csv_rows: CSV row counts do not match their names (damaged?)");
  }
  for (std::size_t i = 0; i < names.size(); ++i) out.csv_rows[names[i]] = rows[i];
  return out;
}

void OutputRecord::count(const io::CsvWriter& csv) {
  csv_rows[csv.path().filename().string()] = static_cast<std::int64_t>(csv.rows());
}

std::unique_ptr<io::CsvWriter> open_history(const std::filesystem::path& path,
                                            const std::vector<std::string>& columns,
                                            const OutputRecord* resume) {
  if (!resume) return std::make_unique<io::CsvWriter>(path, columns);
  const auto it = resume->csv_rows.find(path.filename().string());
  if (it == resume->csv_rows.end()) {
    throw core::InputError("the checkpoint has no record of " + path.filename().string() +
                           " (written by another kind of run?)");
  }
  return std::make_unique<io::CsvWriter>(path, columns, static_cast<std::size_t>(it->second));
}

}  // namespace seiche::run
