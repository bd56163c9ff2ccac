#pragma once
// HDF5 checkpoints (docs/architecture.md "State and restart"): named 1D datasets ("fluid/x") and
// attributes of the root group ("time"), each part of the model (fluid, structure, coupling)
// under its own group. Written to NAME.tmp and renamed into place on commit(), so a crash or a
// full disk never leaves a half-written checkpoint and the previous one stays intact.
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace seiche::io {

class CheckpointWriter {
 public:
  // Creates `path`.tmp. Throws IoError.
  explicit CheckpointWriter(std::filesystem::path path);
  ~CheckpointWriter();  // without commit(): the temporary file is removed
  CheckpointWriter(const CheckpointWriter&) = delete;
  CheckpointWriter& operator=(const CheckpointWriter&) = delete;

  // A dataset at `name` ("group/sub/name"; groups are created as needed).
  void write(const std::string& name, std::span<const double> values);
  void write(const std::string& name, std::span<const std::int64_t> values);
  void write(const std::string& name, std::span<const std::int32_t> values);
  void write(const std::string& name, std::span<const std::uint8_t> values);
  // Scalars are datasets of one value.
  void write(const std::string& name, double value) {
    write(name, std::span<const double>(&value, 1));
  }
  void write(const std::string& name, std::int64_t value) {
    write(name, std::span<const std::int64_t>(&value, 1));
  }
  // A text attribute of the root group (metadata: version, case).
  void attribute(const std::string& name, const std::string& value);
  // Closes the file and renames it onto `path`. Throws IoError (the previous file is intact).
  void commit();

 private:
  template <class T>
  void write_array(const std::string& name, std::span<const T> values);
  std::filesystem::path path_, tmp_;
  std::int64_t file_ = -1;  // hid_t
};

class CheckpointReader {
 public:
  // Opens `path`. Throws InputError when it is missing or not an HDF5 file.
  explicit CheckpointReader(const std::filesystem::path& path);
  ~CheckpointReader();
  CheckpointReader(const CheckpointReader&) = delete;
  CheckpointReader& operator=(const CheckpointReader&) = delete;

  bool has(const std::string& name) const;
  // Datasets; an InputError names the file and the dataset when it is missing or of another
  // type (a checkpoint of another kind of case, or a damaged file).
  std::vector<double> doubles(const std::string& name) const;
  std::vector<std::int64_t> int64s(const std::string& name) const;
  std::vector<std::int32_t> int32s(const std::string& name) const;
  std::vector<std::uint8_t> uint8s(const std::string& name) const;
  // Scalars (datasets of one value).
  double real(const std::string& name) const;
  std::int64_t integer(const std::string& name) const;
  // A text attribute of the root group.
  std::string text(const std::string& attribute) const;
  bool has_text(const std::string& attribute) const;
  const std::filesystem::path& path() const { return path_; }

 private:
  template <class T>
  std::vector<T> read_array(const std::string& name) const;
  template <class T>
  T read_scalar(const std::string& name) const;
  std::filesystem::path path_;
  std::int64_t file_ = -1;
};

}  // namespace seiche::io
