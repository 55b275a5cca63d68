// Reader of fields.h5 (docs/file-formats.md): the 1-D datasets /cells/<column> of
// equal length, and the attributes of /metadata (a group or a dataset).
#include <hdf5.h>

#include <stdexcept>

#include "rheology/cellTable.hpp"

namespace wetgran::rheology {
namespace {

// Owns one HDF5 identifier; closes it with the matching H5*close.
class Handle {
 public:
  Handle(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
  ~Handle() {
    if (id_ >= 0) close_(id_);
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  hid_t get() const { return id_; }
  bool valid() const { return id_ >= 0; }

 private:
  hid_t id_;
  herr_t (*close_)(hid_t);
};

// HDF5 prints its own error stack to stderr by default; we report our own messages.
struct SilenceHdf5Errors {
  H5E_auto2_t func = nullptr;
  void* data = nullptr;
  SilenceHdf5Errors() {
    H5Eget_auto2(H5E_DEFAULT, &func, &data);
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  }
  ~SilenceHdf5Errors() { H5Eset_auto2(H5E_DEFAULT, func, data); }
};

template <typename T>
std::vector<T> readColumn(hid_t file, const std::string& fileName, const std::string& name,
                          hid_t memType) {
  const std::string path = "/cells/" + name;
  if (H5Lexists(file, "/cells", H5P_DEFAULT) <= 0 || H5Lexists(file, path.c_str(), H5P_DEFAULT) <= 0) {
    throw std::runtime_error(fileName + ": dataset '" + path + "' is missing");
  }
  Handle set(H5Dopen2(file, path.c_str(), H5P_DEFAULT), H5Dclose);
  if (!set.valid()) throw std::runtime_error(fileName + ": cannot open dataset '" + path + "'");
  Handle space(H5Dget_space(set.get()), H5Sclose);
  if (H5Sget_simple_extent_ndims(space.get()) != 1) {
    throw std::runtime_error(fileName + ": dataset '" + path + "' must be 1-D");
  }
  hsize_t n = 0;
  H5Sget_simple_extent_dims(space.get(), &n, nullptr);
  Handle type(H5Dget_type(set.get()), H5Tclose);
  const H5T_class_t cls = H5Tget_class(type.get());
  if (cls != H5T_FLOAT && cls != H5T_INTEGER) {
    throw std::runtime_error(fileName + ": dataset '" + path + "' is not numeric");
  }
  std::vector<T> values(n);
  if (n > 0 && H5Dread(set.get(), memType, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) < 0) {
    throw std::runtime_error(fileName + ": cannot read dataset '" + path + "'");
  }
  return values;
}

std::optional<double> readNumberAttribute(hid_t object, const char* name) {
  if (H5Aexists(object, name) <= 0) return std::nullopt;
  Handle attr(H5Aopen(object, name, H5P_DEFAULT), H5Aclose);
  double value = 0.0;
  if (!attr.valid() || H5Aread(attr.get(), H5T_NATIVE_DOUBLE, &value) < 0) return std::nullopt;
  return value;
}

std::string readStringAttribute(hid_t object, const char* name) {
  if (H5Aexists(object, name) <= 0) return "";
  Handle attr(H5Aopen(object, name, H5P_DEFAULT), H5Aclose);
  Handle type(H5Aget_type(attr.get()), H5Tclose);
  if (H5Tget_class(type.get()) != H5T_STRING) return "";
  if (H5Tis_variable_str(type.get()) > 0) {
    char* text = nullptr;
    Handle mem(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(mem.get(), H5T_VARIABLE);
    if (H5Aread(attr.get(), mem.get(), &text) < 0 || text == nullptr) return "";
    std::string out(text);
    H5free_memory(text);
    return out;
  }
  const std::size_t size = H5Tget_size(type.get());
  std::string out(size, '\0');
  if (H5Aread(attr.get(), type.get(), out.data()) < 0) return "";
  out.resize(out.find('\0') == std::string::npos ? size : out.find('\0'));
  return out;
}

}  // namespace

bool isHdf5File(const std::filesystem::path& file) {
  SilenceHdf5Errors quiet;
  return H5Fis_hdf5(file.c_str()) > 0;
}

CellTable readCellTableHdf5(const std::filesystem::path& file) {
  SilenceHdf5Errors quiet;
  const std::string fileName = file.string();
  Handle h5(H5Fopen(fileName.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  if (!h5.valid()) throw std::runtime_error("cannot open '" + fileName + "' as HDF5");

  CellTable t;
  std::vector<double>* columns[] = {&t.r,  &t.z,   &t.phi, &t.gammadot, &t.tau,  &t.p,
                                    &t.eta, &t.I, &t.mu,  &t.count};
  const auto& names = cellTableColumns();
  for (std::size_t k = 0; k < 10; ++k) {
    *columns[k] = readColumn<double>(h5.get(), fileName, names[k], H5T_NATIVE_DOUBLE);
  }
  t.flags = readColumn<std::uint32_t>(h5.get(), fileName, "flags", H5T_NATIVE_UINT32);
  const std::size_t n = t.r.size();
  for (std::size_t k = 0; k < 10; ++k) {
    if (columns[k]->size() != n) {
      throw std::runtime_error(fileName + ": dataset '/cells/" + names[k] + "' has " +
                               std::to_string(columns[k]->size()) + " entries, '/cells/r' has " +
                               std::to_string(n));
    }
  }
  if (t.flags.size() != n) {
    throw std::runtime_error(fileName + ": dataset '/cells/flags' has " +
                             std::to_string(t.flags.size()) + " entries, '/cells/r' has " +
                             std::to_string(n));
  }
  t.run.assign(n, 0);

  CellTable::Run run;
  run.file = file;
  if (H5Lexists(h5.get(), "/metadata", H5P_DEFAULT) > 0) {
    Handle meta(H5Oopen(h5.get(), "/metadata", H5P_DEFAULT), H5Oclose);
    if (meta.valid()) {
      run.particleDiameter = readNumberAttribute(meta.get(), "particleDiameter");
      run.particleDensity = readNumberAttribute(meta.get(), "particleDensity");
      run.version = readStringAttribute(meta.get(), "version");
    }
  }
  t.runs.push_back(run);
  return t;
}

}  // namespace wetgran::rheology
