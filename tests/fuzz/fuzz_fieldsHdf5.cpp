// libFuzzer target: the cell-table reader of fields.h5 (rheology/readers/cellTableHdf5,
// through common/hdf5File). The bytes are written to a temporary file and opened like
// a user's file. Findings inside HDF5's own C library are upstream's and are
// set aside (tests/fuzz/runFuzz.sh); ours must not crash. Seed: a tiny fields.h5
// written by fuzz_make_seeds. docs/testing.md.
#include <cstddef>
#include <cstdint>
#include <exception>

#include "rheology/readers/cellTable.hpp"
#include "tests/fuzz/fuzzInput.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static wetgran::fuzz::InputFile input(".h5");
  const auto& path = input.write(data, size);
  try {
    const auto table = wetgran::rheology::readCellTableHdf5(path);
    (void)table.particleDiameter();
    (void)table.particleDensity();
  } catch (const std::exception&) {
    // refused with a message naming the file and the dataset
  }
  return 0;
}
