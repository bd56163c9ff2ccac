#include "io/checkpoint_file.hpp"

#include <hdf5.h>

#include <type_traits>

#include "core/error.hpp"

namespace seiche::io {

namespace {

template <class T>
hid_t native_type() {
  if constexpr (std::is_same_v<T, double>) return H5T_NATIVE_DOUBLE;
  if constexpr (std::is_same_v<T, std::int64_t>) return H5T_NATIVE_INT64;
  if constexpr (std::is_same_v<T, std::int32_t>) return H5T_NATIVE_INT32;
  if constexpr (std::is_same_v<T, std::uint8_t>) return H5T_NATIVE_UINT8;
}

// HDF5 prints its own error stack by default; seiche reports errors itself.
void silence_hdf5() {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
}

// Closes an HDF5 handle at the end of a scope.
struct Handle {
  hid_t id;
  herr_t (*close)(hid_t);
  ~Handle() {
    if (id >= 0) close(id);
  }
};

}  // namespace

CheckpointWriter::CheckpointWriter(std::filesystem::path path)
    : path_(std::move(path)), tmp_(path_.string() + ".tmp") {
  silence_hdf5();
  file_ = H5Fcreate(tmp_.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (file_ < 0) {
    throw core::IoError("cannot create checkpoint " + tmp_.string() +
                        " (check that the output folder is writable)");
  }
}

CheckpointWriter::~CheckpointWriter() {
  if (file_ < 0) return;
  H5Fclose(file_);
  std::error_code ignored;
  std::filesystem::remove(tmp_, ignored);
}

template <class T>
void CheckpointWriter::write_array(const std::string& name, std::span<const T> values) {
  const hsize_t n = values.size();
  const Handle space{H5Screate_simple(1, &n, nullptr), H5Sclose};
  const Handle links{H5Pcreate(H5P_LINK_CREATE), H5Pclose};
  H5Pset_create_intermediate_group(links.id, 1);
  const Handle set{H5Dcreate2(file_, name.c_str(), native_type<T>(), space.id, links.id,
                              H5P_DEFAULT, H5P_DEFAULT),
                   H5Dclose};
  if (set.id < 0 || (n > 0 && H5Dwrite(set.id, native_type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT,
                                       values.data()) < 0)) {
    throw core::IoError("failed writing dataset " + name + " to " + tmp_.string() +
                        " (disk full?)");
  }
}

void CheckpointWriter::write(const std::string& name, std::span<const double> v) {
  write_array(name, v);
}
void CheckpointWriter::write(const std::string& name, std::span<const std::int64_t> v) {
  write_array(name, v);
}
void CheckpointWriter::write(const std::string& name, std::span<const std::int32_t> v) {
  write_array(name, v);
}
void CheckpointWriter::write(const std::string& name, std::span<const std::uint8_t> v) {
  write_array(name, v);
}

void CheckpointWriter::attribute(const std::string& name, const std::string& value) {
  const Handle type{H5Tcopy(H5T_C_S1), H5Tclose};
  H5Tset_size(type.id, std::max<std::size_t>(value.size(), 1));
  const Handle space{H5Screate(H5S_SCALAR), H5Sclose};
  const Handle a{H5Acreate2(file_, name.c_str(), type.id, space.id, H5P_DEFAULT, H5P_DEFAULT),
                 H5Aclose};
  const std::string stored = value.empty() ? std::string(1, '\0') : value;
  if (a.id < 0 || H5Awrite(a.id, type.id, stored.data()) < 0) {
    throw core::IoError("failed writing attribute " + name + " to " + tmp_.string());
  }
}

void CheckpointWriter::commit() {
  const bool flushed = H5Fflush(file_, H5F_SCOPE_GLOBAL) >= 0;
  const bool closed = H5Fclose(file_) >= 0;
  file_ = -1;
  std::error_code ec;
  if (!flushed || !closed) {
    std::filesystem::remove(tmp_, ec);
    throw core::IoError("failed writing checkpoint " + tmp_.string() +
                        " (disk full?); the previous checkpoints are intact");
  }
  std::filesystem::rename(tmp_, path_, ec);
  if (ec) {
    std::error_code ignored;
    std::filesystem::remove(tmp_, ignored);
    throw core::IoError("cannot rename " + tmp_.string() + " to " + path_.string() + ": " +
                        ec.message());
  }
}

CheckpointReader::CheckpointReader(const std::filesystem::path& path) : path_(path) {
  silence_hdf5();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw core::InputError("checkpoint " + path.string() + " does not exist");
  }
  file_ = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (file_ < 0) {
    throw core::InputError("checkpoint " + path.string() +
                           " is not a readable HDF5 file (damaged or truncated?); restart from "
                           "an earlier checkpoint");
  }
}

CheckpointReader::~CheckpointReader() {
  if (file_ >= 0) H5Fclose(file_);
}

bool CheckpointReader::has(const std::string& name) const {
  // Each parent group must exist before H5Lexists may be asked about the child.
  for (std::size_t slash = name.find('/'); slash != std::string::npos;
       slash = name.find('/', slash + 1)) {
    if (H5Lexists(file_, name.substr(0, slash).c_str(), H5P_DEFAULT) <= 0) return false;
  }
  return H5Lexists(file_, name.c_str(), H5P_DEFAULT) > 0;
}

template <class T>
std::vector<T> CheckpointReader::read_array(const std::string& name) const {
  const auto missing = [&](const std::string& what) {
    return core::InputError("checkpoint " + path_.string() + ": dataset " + name + " " + what +
                            " (a checkpoint of another kind of case, or a damaged file)");
  };
  if (!has(name)) throw missing("is missing");
  const Handle set{H5Dopen2(file_, name.c_str(), H5P_DEFAULT), H5Dclose};
  const Handle space{H5Dget_space(set.id), H5Sclose};
  const Handle type{H5Dget_type(set.id), H5Tclose};
  if (set.id < 0 || space.id < 0 || H5Sget_simple_extent_ndims(space.id) != 1 ||
      H5Tequal(type.id, native_type<T>()) <= 0) {
    throw missing("has an unexpected type or shape");
  }
  hsize_t n = 0;
  H5Sget_simple_extent_dims(space.id, &n, nullptr);
  std::vector<T> values(n);
  if (n > 0 &&
      H5Dread(set.id, native_type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) < 0) {
    throw missing("cannot be read");
  }
  return values;
}

std::vector<double> CheckpointReader::doubles(const std::string& n) const {
  return read_array<double>(n);
}
std::vector<std::int64_t> CheckpointReader::int64s(const std::string& n) const {
  return read_array<std::int64_t>(n);
}
std::vector<std::int32_t> CheckpointReader::int32s(const std::string& n) const {
  return read_array<std::int32_t>(n);
}
std::vector<std::uint8_t> CheckpointReader::uint8s(const std::string& n) const {
  return read_array<std::uint8_t>(n);
}

template <class T>
T CheckpointReader::read_scalar(const std::string& name) const {
  const std::vector<T> values = read_array<T>(name);
  if (values.size() != 1) {
    throw core::InputError("checkpoint " + path_.string() + ": " + name +
                           " should hold one value (a damaged file?)");
  }
  return values[0];
}

double CheckpointReader::real(const std::string& name) const {
  return read_scalar<double>(name);
}
std::int64_t CheckpointReader::integer(const std::string& name) const {
  return read_scalar<std::int64_t>(name);
}

bool CheckpointReader::has_text(const std::string& name) const {
  return H5Aexists(file_, name.c_str()) > 0;
}

std::string CheckpointReader::text(const std::string& name) const {
  const auto fail = [&]() {
    return core::InputError("checkpoint " + path_.string() + ": attribute " + name +
                            " is missing or unreadable (not a seiche checkpoint, or damaged)");
  };
  if (H5Aexists(file_, name.c_str()) <= 0) throw fail();
  const Handle a{H5Aopen(file_, name.c_str(), H5P_DEFAULT), H5Aclose};
  const Handle type{H5Aget_type(a.id), H5Tclose};
  if (a.id < 0 || type.id < 0 || H5Tget_class(type.id) != H5T_STRING) throw fail();
  std::string value(H5Tget_size(type.id), '\0');
  if (H5Aread(a.id, type.id, value.data()) < 0) throw fail();
  value.resize(value.find('\0') == std::string::npos ? value.size() : value.find('\0'));
  return value;
}

}  // namespace seiche::io
