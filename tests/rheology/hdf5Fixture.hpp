#pragma once
// Writes a CellTable as fields.h5 (docs/file-formats.md layout) for the reader tests,
// with hooks to break it: a column left out, one of a different length.
#include <hdf5.h>

#include <filesystem>
#include <string>

#include "rheology/cellTable.hpp"

namespace wetgran::rheology::fixtures {

struct Hdf5FixtureOptions {
  std::string omitColumn;       // leave this dataset out
  std::string shortColumn;      // write this one with one entry less
  bool withMetadata = true;
};

inline void writeColumn(hid_t group, const std::string& name, hid_t type, std::size_t n, const void* data) {
  hsize_t dims[1] = {n};
  const hid_t space = H5Screate_simple(1, dims, nullptr);
  const hid_t set = H5Dcreate2(group, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  if (n > 0) H5Dwrite(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data);
  H5Dclose(set);
  H5Sclose(space);
}

inline void writeCellTableHdf5(const std::filesystem::path& file, const CellTable& t,
                               const Hdf5FixtureOptions& o = {}) {
  const hid_t h5 = H5Fcreate(file.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  const hid_t cells = H5Gcreate2(h5, "/cells", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  const std::vector<double>* columns[] = {&t.r, &t.z, &t.phi, &t.gammadot, &t.tau, &t.p, &t.eta, &t.I, &t.mu, &t.count};
  const auto& names = cellTableColumns();
  for (std::size_t k = 0; k < 10; ++k) {
    if (names[k] == o.omitColumn) continue;
    const std::size_t n = columns[k]->size() - (names[k] == o.shortColumn ? 1 : 0);
    writeColumn(cells, names[k], H5T_NATIVE_DOUBLE, n, columns[k]->data());
  }
  if (o.omitColumn != "flags") writeColumn(cells, "flags", H5T_NATIVE_UINT32, t.flags.size(), t.flags.data());
  H5Gclose(cells);
  if (o.withMetadata) {
    const hid_t meta = H5Gcreate2(h5, "/metadata", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    const hid_t scalar = H5Screate(H5S_SCALAR);
    const double values[2] = {*t.runs.at(0).particleDiameter, *t.runs.at(0).particleDensity};
    const char* keys[2] = {"particleDiameter", "particleDensity"};
    for (int k = 0; k < 2; ++k) {
      const hid_t a = H5Acreate2(meta, keys[k], H5T_NATIVE_DOUBLE, scalar, H5P_DEFAULT, H5P_DEFAULT);
      H5Awrite(a, H5T_NATIVE_DOUBLE, &values[k]);
      H5Aclose(a);
    }
    const hid_t str = H5Tcopy(H5T_C_S1);
    H5Tset_size(str, H5T_VARIABLE);
    const char* version = "test-fixture";
    const hid_t a = H5Acreate2(meta, "version", str, scalar, H5P_DEFAULT, H5P_DEFAULT);
    H5Awrite(a, str, &version);
    H5Aclose(a);
    H5Tclose(str);
    H5Sclose(scalar);
    H5Gclose(meta);
  }
  H5Fclose(h5);
}

}  // namespace wetgran::rheology::fixtures
