#pragma once
// A thin RAII layer over the HDF5 C API for the files dem/io writes (snapshots,
// checkpoints): one class that owns an open file and reads or writes whole 1-D and
// N x 3 datasets and scalar attributes by path. Every failure throws an
// std::runtime_error that names the file and the dataset, so a user sees which file
// is broken instead of HDF5's error stack.
#include <cstdint>
#include <string>
#include <vector>

#include "dem/core/vector.hpp"

namespace wetgran::dem::io {

class Hdf5File {
 public:
  enum class Mode { create, read };
  // create: truncates or creates `path`; read: opens an existing file read-only and
  // throws "<path>: ..." if it is missing, truncated or not HDF5.
  Hdf5File(const std::string& path, Mode mode);
  ~Hdf5File();
  Hdf5File(const Hdf5File&) = delete;
  Hdf5File& operator=(const Hdf5File&) = delete;

  const std::string& path() const { return path_; }
  // Flushes and closes now (the destructor also closes, but cannot report errors).
  void close();

  void createGroup(const std::string& group);
  bool exists(const std::string& object) const;

  // Whole datasets. Vec3 arrays are stored as N x 3 doubles.
  void write(const std::string& name, const std::vector<double>& values);
  void write(const std::string& name, const std::vector<std::uint64_t>& values);
  void write(const std::string& name, const std::vector<std::uint32_t>& values);
  void write(const std::string& name, const std::vector<std::uint8_t>& values);
  void write(const std::string& name, const std::vector<Vec3>& values);
  void writeText(const std::string& name, const std::string& text);  // scalar string dataset

  std::vector<double> readDoubles(const std::string& name) const;
  std::vector<std::uint64_t> readUint64(const std::string& name) const;
  std::vector<std::uint32_t> readUint32(const std::string& name) const;
  std::vector<std::uint8_t> readUint8(const std::string& name) const;
  std::vector<Vec3> readVec3(const std::string& name) const;
  std::string readText(const std::string& name) const;

  // Scalar attributes on a group or dataset ("/" for the file).
  void setAttribute(const std::string& object, const std::string& name, double value);
  void setAttribute(const std::string& object, const std::string& name, std::int64_t value);
  void setAttribute(const std::string& object, const std::string& name, const std::string& value);
  double doubleAttribute(const std::string& object, const std::string& name) const;
  std::int64_t integerAttribute(const std::string& object, const std::string& name) const;
  std::string textAttribute(const std::string& object, const std::string& name) const;

 private:
  void writeRaw(const std::string& name, std::int64_t type, const void* data, std::size_t rows,
                std::size_t columns);
  std::size_t readRaw(const std::string& name, std::int64_t type, std::size_t columns,
                      std::vector<unsigned char>& bytes, std::size_t elementSize) const;
  [[noreturn]] void fail(const std::string& what) const;

  std::string path_;
  std::int64_t file_ = -1;  // hid_t
};

}  // namespace wetgran::dem::io
