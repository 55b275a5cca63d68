#pragma once
// A thin RAII layer over the HDF5 C API, shared by every stage that reads or writes
// HDF5 (dem/io's snapshots and checkpoints, dem/coarse_graining's fields.h5, and
// rheology's reader of it): one class that owns an open file and reads or writes whole
// datasets (1-D, or rows x columns row-major) and scalar attributes by path. Every
// failure throws an std::runtime_error that names the file and the dataset, so a user
// sees which file is broken instead of HDF5's error stack.
//
// Numbers are stored little-endian (H5T_IEEE_F64LE, H5T_STD_U32LE, ...), which on the
// x86-64 machines we run on is the native layout: docs/file-formats.md.
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace wetgran::common {

// True if `path` is a readable file that starts with the HDF5 signature.
bool isHdf5File(const std::string& path);

class Hdf5File {
 public:
  enum class Mode { create, read };
  // create: truncates or creates `path`; read: opens an existing file read-only and
  // throws "<shown>: ..." if it is missing, truncated or not HDF5. `shownPath` is the
  // name errors give (the target of an atomic write, not its temporary); empty: path.
  Hdf5File(const std::string& path, Mode mode, const std::string& shownPath = {});
  ~Hdf5File();
  Hdf5File(const Hdf5File&) = delete;
  Hdf5File& operator=(const Hdf5File&) = delete;

  // The path errors name.
  const std::string& path() const { return shownPath_; }
  // Flushes and closes now (the destructor also closes, but cannot report errors).
  void close();

  void createGroup(const std::string& group);
  bool exists(const std::string& object) const;
  bool hasAttribute(const std::string& object, const std::string& name) const;

  // Whole 1-D datasets.
  void write(const std::string& name, const std::vector<double>& values);
  void write(const std::string& name, const std::vector<std::uint64_t>& values);
  void write(const std::string& name, const std::vector<std::uint32_t>& values);
  void write(const std::string& name, const std::vector<std::uint8_t>& values);
  // N x 3 doubles.
  void write(const std::string& name, const std::vector<Eigen::Vector3d>& values);
  // values.size() / columns rows of `columns` values, row-major (columns > 1: a 2-D dataset).
  void writeRows(const std::string& name, const std::vector<double>& values, std::size_t columns);
  void writeRows(const std::string& name, const std::vector<std::int32_t>& values, std::size_t columns);
  void writeText(const std::string& name, const std::string& text);  // scalar string dataset

  // Whole datasets; HDF5 converts stored numbers to the type asked for. The plain
  // forms want a 1-D dataset; `columns` > 1 wants rows x columns and returns them flat.
  std::vector<double> readDoubles(const std::string& name) const;
  std::vector<double> readDoubles(const std::string& name, std::size_t columns) const;
  std::vector<std::uint64_t> readUint64(const std::string& name) const;
  std::vector<std::uint32_t> readUint32(const std::string& name) const;
  std::vector<std::uint8_t> readUint8(const std::string& name) const;
  std::vector<Eigen::Vector3d> readVec3(const std::string& name) const;
  std::string readText(const std::string& name) const;

  // Scalar attributes on a group or dataset ("/" for the file). Text is a
  // variable-length UTF-8 string, or with setFixedTextAttribute a fixed-length,
  // null-padded ASCII one (what fields.h5 stores, docs/file-formats.md).
  void setAttribute(const std::string& object, const std::string& name, double value);
  void setAttribute(const std::string& object, const std::string& name, std::int64_t value);
  void setAttribute(const std::string& object, const std::string& name, const std::string& value);
  void setFixedTextAttribute(const std::string& object, const std::string& name, const std::string& value);
  double doubleAttribute(const std::string& object, const std::string& name) const;
  std::int64_t integerAttribute(const std::string& object, const std::string& name) const;
  std::string textAttribute(const std::string& object, const std::string& name) const;

 private:
  void writeRaw(const std::string& name, std::int64_t fileType, std::int64_t memoryType,
                const void* data, std::size_t rows, std::size_t columns);
  std::size_t readRaw(const std::string& name, std::int64_t type, std::size_t columns,
                      std::vector<unsigned char>& bytes, std::size_t elementSize) const;
  void writeAttribute(const std::string& object, const std::string& name, std::int64_t fileType,
                      std::int64_t memoryType, const void* value);
  [[noreturn]] void fail(const std::string& what) const;

  std::string shownPath_;
  std::int64_t file_ = -1;  // hid_t
};

}  // namespace wetgran::common
