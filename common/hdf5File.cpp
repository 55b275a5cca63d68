// Over 400 lines for one reason: the whole layer over the HDF5 C API (handles, datasets,
// attributes, and the integrity checksums of issue 17) shares one private handle class
// and one error path; split, each part would need both.
#include "common/hdf5File.hpp"

#include <hdf5.h>
#include <zlib.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <limits>
#include <filesystem>
#include <functional>
#include <stdexcept>

namespace wetgran::common {

using Vec3 = Eigen::Vector3d;
static_assert(sizeof(Vec3) == 3 * sizeof(double), "Vec3 must be three packed doubles");
static_assert(sizeof(hid_t) == sizeof(std::int64_t), "HDF5 >= 1.10 expected (64-bit hid_t)");

namespace {

// Once per process, before any other HDF5 call (H5dont_atexit must come first):
//  - HDF5 prints its own error stack to stderr by default; we report through
//    exceptions that name the file instead, so the stack is switched off.
//  - HDF5 1.10 cannot recover from a failed H5Fclose (a full disk: its last metadata
//    flush fails): the file stays registered with its shared part half torn down, and
//    the library's shutdown at exit (H5_term_library -> H5F__close_cb) then crashes
//    with SIGSEGV, after our clear message. Neither H5F_CLOSE_STRONG nor a second
//    H5Fclose nor an explicit H5close avoids it (each crashes the same way). So the
//    library is not shut down at exit: every file we open is closed by its Hdf5File
//    (RAII), and what a failed close leaves behind is released by the operating
//    system with the process (issue 17, item 3).
void silenceHdf5ErrorStack() {
  static const bool silenced = [] {
    H5dont_atexit();
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    return true;
  }();
  (void)silenced;
}

// What the operating system said about the last failed write, for "(disk full?: ...)".
std::string writeFailureReason(int error) {
  return error == 0 ? std::string("disk full?") : std::string("disk full?: ") + std::strerror(error);
}

// Closes an HDF5 handle of any kind on scope exit.
class Handle {
 public:
  explicit Handle(hid_t id) : id_(id) {}
  ~Handle() {
    if (id_ >= 0) closeAny(id_);
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  hid_t get() const { return id_; }
  bool valid() const { return id_ >= 0; }

 private:
  static void closeAny(hid_t id) {
    switch (H5Iget_type(id)) {
      case H5I_DATASET: H5Dclose(id); break;
      case H5I_DATASPACE: H5Sclose(id); break;
      case H5I_DATATYPE: H5Tclose(id); break;
      case H5I_ATTR: H5Aclose(id); break;
      case H5I_GROUP: H5Gclose(id); break;
      case H5I_GENPROP_LST: H5Pclose(id); break;
      default: H5Oclose(id); break;
    }
  }
  hid_t id_;
};

// The integrity attributes (enableChecksums): the root names the kind, each dataset
// carries its own value.
constexpr const char* checksumKind = "checksum";
constexpr const char* checksumName = "crc32";

std::uint32_t crc32Of(const void* data, std::size_t bytes) {
  const uLong start = crc32_z(0L, Z_NULL, 0);
  return bytes == 0 ? static_cast<std::uint32_t>(start)
                    : static_cast<std::uint32_t>(
                          crc32_z(start, static_cast<const Bytef*>(data), bytes));
}

std::string hex(std::uint32_t value) {
  char text[16];
  std::snprintf(text, sizeof text, "0x%08x", static_cast<unsigned>(value));
  return text;
}

hid_t variableLengthString() {
  hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, H5T_VARIABLE);
  H5Tset_cset(type, H5T_CSET_UTF8);
  return type;
}

}  // namespace

bool isHdf5File(const std::string& path) {
  silenceHdf5ErrorStack();
  return H5Fis_hdf5(path.c_str()) > 0;
}

Hdf5File::Hdf5File(const std::string& path, Mode mode, const std::string& shownPath)
    : shownPath_(shownPath.empty() ? path : shownPath) {
  silenceHdf5ErrorStack();
  if (mode == Mode::create) {
    file_ = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    if (file_ < 0) fail("cannot create the file (does its folder exist and is it writable?)");
    return;
  }
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) fail("file does not exist");
  if (H5Fis_hdf5(path.c_str()) <= 0) fail("not an HDF5 file (empty, truncated or of another format)");
  file_ = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (file_ < 0) fail("cannot open the HDF5 file (truncated or corrupt)");
  checksummed_ = hasAttribute("/", checksumKind);
  if (checksummed_ && textAttribute("/", checksumKind) != checksumName) {
    fail("root attribute 'checksum' is '" + textAttribute("/", checksumKind) +
         "'; this program verifies '" + checksumName + "' only");
  }
}

Hdf5File::~Hdf5File() {
  if (file_ >= 0) H5Fclose(file_);
}

void Hdf5File::close() {
  if (file_ < 0) return;
  errno = 0;
  const herr_t status = H5Fclose(file_);
  const int error = errno;
  // A failed close is never retried: HDF5 keeps the id but not a usable file behind
  // it (silenceHdf5ErrorStack); the caller removes the file.
  file_ = -1;
  if (status < 0) fail("cannot flush and close the file (" + writeFailureReason(error) + ")");
}

void Hdf5File::fail(const std::string& what) const {
  throw std::runtime_error(shownPath_ + ": " + what);
}

void Hdf5File::enableChecksums() {
  setAttribute("/", checksumKind, std::string(checksumName));
  checksummed_ = true;
}

void Hdf5File::storeChecksum(std::int64_t dataset, const void* data, std::size_t bytes) {
  if (!checksummed_) return;
  const std::uint32_t crc = crc32Of(data, bytes);
  Handle space(H5Screate(H5S_SCALAR));
  Handle attr(H5Acreate2(dataset, checksumName, H5T_STD_U32LE, space.get(), H5P_DEFAULT, H5P_DEFAULT));
  if (!attr.valid() || H5Awrite(attr.get(), H5T_NATIVE_UINT32, &crc) < 0) {
    fail("cannot write the checksum of a dataset (disk full?)");
  }
}

// `memoryType` < 0: `data` are the stored bytes themselves (text). Otherwise, if the
// values were converted on reading (another type asked for than stored), the stored
// values are read again as they are, so the sum is always over what the file holds.
void Hdf5File::verifyChecksum(std::int64_t dataset, const std::string& name, std::int64_t memoryType,
                              const void* data, std::size_t bytes) const {
  if (!checksummed_) return;
  if (H5Aexists(dataset, checksumName) <= 0) {
    fail("dataset '" + name + "' has no checksum (attribute '" + checksumName +
         "') though the file carries them: the file is damaged");
  }
  std::uint32_t stored = 0;
  Handle attr(H5Aopen(dataset, checksumName, H5P_DEFAULT));
  if (!attr.valid() || H5Aread(attr.get(), H5T_NATIVE_UINT32, &stored) < 0) {
    fail("cannot read the checksum of dataset '" + name + "': the file is damaged");
  }
  std::vector<unsigned char> asStored;
  if (memoryType >= 0) {
    Handle fileType(H5Dget_type(dataset));
    if (H5Tequal(fileType.get(), memoryType) <= 0) {
      Handle native(H5Tget_native_type(fileType.get(), H5T_DIR_ASCEND));
      Handle space(H5Dget_space(dataset));
      asStored.resize(static_cast<std::size_t>(H5Sget_simple_extent_npoints(space.get())) *
                      H5Tget_size(native.get()));
      if (!asStored.empty() &&
          H5Dread(dataset, native.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, asStored.data()) < 0) {
        fail("cannot read dataset '" + name + "' (truncated or corrupt file)");
      }
      data = asStored.data();
      bytes = asStored.size();
    }
  }
  const std::uint32_t computed = crc32Of(data, bytes);
  if (computed != stored) {
    fail("dataset '" + name + "' fails its checksum (CRC-32 stored " + hex(stored) + ", computed " +
         hex(computed) + "): the file is damaged");
  }
}

void Hdf5File::createGroup(const std::string& group) {
  Handle g(H5Gcreate2(file_, group.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
  if (!g.valid()) fail("cannot create group '" + group + "'");
}

bool Hdf5File::exists(const std::string& object) const {
  if (object.empty() || object == "/") return true;  // the root group always exists
  // H5Lexists needs every parent to exist, so walk the path one link at a time.
  std::string partial;
  std::size_t start = object.front() == '/' ? 1 : 0;
  while (start <= object.size()) {
    const std::size_t slash = object.find('/', start);
    const std::size_t end = slash == std::string::npos ? object.size() : slash;
    partial += "/" + object.substr(start, end - start);
    if (H5Lexists(file_, partial.c_str(), H5P_DEFAULT) <= 0) return false;
    if (slash == std::string::npos) break;
    start = slash + 1;
  }
  return true;
}

bool Hdf5File::hasAttribute(const std::string& object, const std::string& name) const {
  return exists(object) && H5Aexists_by_name(file_, object.c_str(), name.c_str(), H5P_DEFAULT) > 0;
}

void Hdf5File::writeRaw(const std::string& name, std::int64_t fileType, std::int64_t memoryType,
                        const void* data, std::size_t rows, std::size_t columns) {
  const hsize_t dims[2] = {rows, columns};
  Handle space(H5Screate_simple(columns == 1 ? 1 : 2, dims, nullptr));
  Handle set(H5Dcreate2(file_, name.c_str(), fileType, space.get(), H5P_DEFAULT, H5P_DEFAULT,
                        H5P_DEFAULT));
  if (!set.valid()) fail("cannot create dataset '" + name + "'");
  errno = 0;
  if (rows * columns > 0 &&
      H5Dwrite(set.get(), memoryType, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0) {
    fail("cannot write dataset '" + name + "' (" + writeFailureReason(errno) + ")");
  }
  storeChecksum(set.get(), data, rows * columns * H5Tget_size(memoryType));
}

void Hdf5File::write(const std::string& name, const std::vector<double>& v) {
  writeRaw(name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, v.data(), v.size(), 1);
}
void Hdf5File::write(const std::string& name, const std::vector<std::uint64_t>& v) {
  writeRaw(name, H5T_STD_U64LE, H5T_NATIVE_UINT64, v.data(), v.size(), 1);
}
void Hdf5File::write(const std::string& name, const std::vector<std::uint32_t>& v) {
  writeRaw(name, H5T_STD_U32LE, H5T_NATIVE_UINT32, v.data(), v.size(), 1);
}
void Hdf5File::write(const std::string& name, const std::vector<std::uint8_t>& v) {
  writeRaw(name, H5T_STD_U8LE, H5T_NATIVE_UINT8, v.data(), v.size(), 1);
}
void Hdf5File::write(const std::string& name, const std::vector<Vec3>& v) {
  writeRaw(name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, v.empty() ? nullptr : v.front().data(),
           v.size(), 3);
}
void Hdf5File::writeRows(const std::string& name, const std::vector<double>& v, std::size_t columns) {
  writeRaw(name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, v.data(), v.size() / columns, columns);
}
void Hdf5File::writeRows(const std::string& name, const std::vector<std::int32_t>& v,
                         std::size_t columns) {
  writeRaw(name, H5T_STD_I32LE, H5T_NATIVE_INT32, v.data(), v.size() / columns, columns);
}

void Hdf5File::writeText(const std::string& name, const std::string& text) {
  Handle type(variableLengthString());
  Handle space(H5Screate(H5S_SCALAR));
  Handle set(H5Dcreate2(file_, name.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT,
                        H5P_DEFAULT));
  const char* pointer = text.c_str();
  if (!set.valid() || H5Dwrite(set.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, &pointer) < 0) {
    fail("cannot write text dataset '" + name + "'");
  }
  storeChecksum(set.get(), text.data(), text.size());
}

namespace {
// A damaged file can claim any extent (up to 2^64 rows): allocating it would end in
// std::bad_alloc, or, where rows * columns * size wraps around, in a buffer too small
// for what H5Dread writes. The values must fit in what the file stores for the
// dataset: its bytes as written, or at most deflate's 1032:1 more where it is
// compressed (a filter pipeline), so a claim beyond that is a corrupt file.
// Returns the message for such a claim, empty if the extent fits.
std::string claimedSizeError(const std::string& name, hid_t set, std::size_t rows, std::size_t columns) {
  Handle fileType(H5Dget_type(set));
  Handle creation(H5Dget_create_plist(set));
  const std::size_t typeSize = fileType.valid() ? H5Tget_size(fileType.get()) : 0;
  const bool filtered = creation.valid() && H5Pget_nfilters(creation.get()) > 0;
  const std::uint64_t stored = H5Dget_storage_size(set);
  const std::uint64_t limit = filtered ? stored * 1032 : stored;
  const std::uint64_t maxValues = typeSize == 0 ? 0 : limit / typeSize;
  if (rows == 0) return {};
  if (typeSize == 0 || columns > maxValues || rows > maxValues / columns ||
      rows * columns > std::numeric_limits<std::size_t>::max() / 16) {
    return "dataset '" + name + "' claims " + std::to_string(rows) + " x " + std::to_string(columns) +
         " values but the file stores " + std::to_string(stored) + " bytes for it (truncated or corrupt file)";
  }
  return {};
}
}  // namespace

std::size_t Hdf5File::readRaw(const std::string& name, std::int64_t type, std::size_t columns,
                              std::vector<unsigned char>& bytes, std::size_t elementSize) const {
  if (!exists(name)) fail("dataset '" + name + "' is missing");
  Handle set(H5Dopen2(file_, name.c_str(), H5P_DEFAULT));
  if (!set.valid()) fail("cannot open dataset '" + name + "'");
  Handle space(H5Dget_space(set.get()));
  const int rank = H5Sget_simple_extent_ndims(space.get());
  hsize_t dims[2] = {0, 0};
  if (rank < 1 || rank > 2) fail("dataset '" + name + "' has an unexpected rank");
  H5Sget_simple_extent_dims(space.get(), dims, nullptr);
  const std::size_t fileColumns = rank == 1 ? 1 : dims[1];
  if (fileColumns != columns) {
    fail("dataset '" + name + "' has " + std::to_string(fileColumns) + " columns, expected " +
         std::to_string(columns));
  }
  const std::size_t rows = dims[0];
  const std::string claim = claimedSizeError(name, set.get(), rows, columns);
  if (!claim.empty()) fail(claim);
  bytes.resize(rows * columns * elementSize);
  if (rows > 0 && H5Dread(set.get(), type, H5S_ALL, H5S_ALL, H5P_DEFAULT, bytes.data()) < 0) {
    fail("cannot read dataset '" + name + "' (truncated or corrupt file)");
  }
  verifyChecksum(set.get(), name, type, bytes.data(), bytes.size());
  return rows;
}

namespace {
template <class T>
std::vector<T> fromBytes(const std::vector<unsigned char>& bytes, std::size_t count) {
  std::vector<T> out(count);
  if (count > 0) std::memcpy(static_cast<void*>(out.data()), bytes.data(), count * sizeof(T));
  return out;
}
}  // namespace

std::vector<double> Hdf5File::readDoubles(const std::string& name) const { return readDoubles(name, 1); }
std::vector<double> Hdf5File::readDoubles(const std::string& name, std::size_t columns) const {
  std::vector<unsigned char> b;
  return fromBytes<double>(b, columns * readRaw(name, H5T_NATIVE_DOUBLE, columns, b, sizeof(double)));
}
std::vector<std::uint64_t> Hdf5File::readUint64(const std::string& name) const {
  std::vector<unsigned char> b;
  return fromBytes<std::uint64_t>(b, readRaw(name, H5T_NATIVE_UINT64, 1, b, 8));
}
std::vector<std::uint32_t> Hdf5File::readUint32(const std::string& name) const {
  std::vector<unsigned char> b;
  return fromBytes<std::uint32_t>(b, readRaw(name, H5T_NATIVE_UINT32, 1, b, 4));
}
std::vector<std::uint8_t> Hdf5File::readUint8(const std::string& name) const {
  std::vector<unsigned char> b;
  return fromBytes<std::uint8_t>(b, readRaw(name, H5T_NATIVE_UINT8, 1, b, 1));
}
std::vector<Vec3> Hdf5File::readVec3(const std::string& name) const {
  std::vector<unsigned char> b;
  return fromBytes<Vec3>(b, readRaw(name, H5T_NATIVE_DOUBLE, 3, b, sizeof(double)));
}

namespace {
// Reads a scalar string from a dataset or attribute, fixed- or variable-length.
template <class ReadFn>
std::string readString(hid_t fileType, ReadFn read, const std::function<void()>& onError) {
  if (H5Tget_class(fileType) != H5T_STRING) onError();
  if (H5Tis_variable_str(fileType) > 0) {
    Handle memType(variableLengthString());
    char* pointer = nullptr;
    if (read(memType.get(), &pointer) < 0 || pointer == nullptr) onError();
    std::string text(pointer);
    H5free_memory(pointer);
    return text;
  }
  // Read with the stored type itself: a null-padded string that fills its size would
  // lose its last character if converted to a null-terminated one of the same size.
  const std::size_t size = H5Tget_size(fileType);
  Handle memType(H5Tcopy(fileType));
  std::string text(size, '\0');
  if (read(memType.get(), text.data()) < 0) onError();
  text.resize(std::strlen(text.c_str()));
  return text;
}
}  // namespace

std::string Hdf5File::readText(const std::string& name) const {
  if (!exists(name)) fail("dataset '" + name + "' is missing");
  Handle set(H5Dopen2(file_, name.c_str(), H5P_DEFAULT));
  Handle type(H5Dget_type(set.get()));
  std::string text = readString(
      type.get(),
      [&](hid_t mem, void* buf) { return H5Dread(set.get(), mem, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf); },
      [&] { fail("cannot read text dataset '" + name + "'"); });
  verifyChecksum(set.get(), name, -1, text.data(), text.size());
  return text;
}

namespace {
hid_t openObject(hid_t file, const std::string& object) {
  return H5Oopen(file, object.c_str(), H5P_DEFAULT);
}
}  // namespace

void Hdf5File::writeAttribute(const std::string& object, const std::string& name,
                              std::int64_t fileType, std::int64_t memoryType, const void* value) {
  Handle target(openObject(file_, object));
  Handle space(H5Screate(H5S_SCALAR));
  Handle attr(H5Acreate2(target.get(), name.c_str(), fileType, space.get(), H5P_DEFAULT,
                         H5P_DEFAULT));
  if (!attr.valid() || H5Awrite(attr.get(), memoryType, value) < 0) {
    fail("cannot write attribute '" + name + "' of '" + object + "'");
  }
}

void Hdf5File::setAttribute(const std::string& object, const std::string& name, double value) {
  writeAttribute(object, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &value);
}

void Hdf5File::setAttribute(const std::string& object, const std::string& name, std::int64_t value) {
  writeAttribute(object, name, H5T_STD_I64LE, H5T_NATIVE_INT64, &value);
}

void Hdf5File::setAttribute(const std::string& object, const std::string& name,
                            const std::string& value) {
  Handle type(variableLengthString());
  const char* pointer = value.c_str();
  writeAttribute(object, name, type.get(), type.get(), &pointer);
}

void Hdf5File::setFixedTextAttribute(const std::string& object, const std::string& name,
                                     const std::string& value) {
  // HDF5 has no zero-length fixed string: an empty text is stored as one null byte.
  const std::string stored = value.empty() ? std::string(1, '\0') : value;
  Handle type(H5Tcopy(H5T_C_S1));
  H5Tset_size(type.get(), stored.size());
  H5Tset_strpad(type.get(), H5T_STR_NULLPAD);
  writeAttribute(object, name, type.get(), type.get(), stored.data());
}

namespace {
hid_t openAttribute(hid_t file, const std::string& object, const std::string& name) {
  if (H5Aexists_by_name(file, object.c_str(), name.c_str(), H5P_DEFAULT) <= 0) return -1;
  return H5Aopen_by_name(file, object.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT);
}
}  // namespace

double Hdf5File::doubleAttribute(const std::string& object, const std::string& name) const {
  Handle attr(openAttribute(file_, object, name));
  double value = 0.0;
  if (!attr.valid() || H5Aread(attr.get(), H5T_NATIVE_DOUBLE, &value) < 0) {
    fail("attribute '" + name + "' of '" + object + "' is missing or unreadable");
  }
  return value;
}

std::int64_t Hdf5File::integerAttribute(const std::string& object, const std::string& name) const {
  Handle attr(openAttribute(file_, object, name));
  std::int64_t value = 0;
  if (!attr.valid() || H5Aread(attr.get(), H5T_NATIVE_INT64, &value) < 0) {
    fail("attribute '" + name + "' of '" + object + "' is missing or unreadable");
  }
  return value;
}

std::string Hdf5File::textAttribute(const std::string& object, const std::string& name) const {
  Handle attr(openAttribute(file_, object, name));
  if (!attr.valid()) fail("attribute '" + name + "' of '" + object + "' is missing");
  Handle type(H5Aget_type(attr.get()));
  return readString(
      type.get(), [&](hid_t mem, void* buf) { return H5Aread(attr.get(), mem, buf); },
      [&] { fail("cannot read attribute '" + name + "' of '" + object + "'"); });
}

}  // namespace wetgran::common
