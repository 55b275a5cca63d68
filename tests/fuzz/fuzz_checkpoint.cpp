// libFuzzer target: the checkpoint reader (dem/io/checkpointFile, through
// common/hdf5File). The bytes are written to a temporary file and opened as
// `wetgran-dem resume` would. Findings inside HDF5's own C library are upstream's and
// are set aside (tests/fuzz/runFuzz.sh); ours must not crash. Seed: a tiny
// checkpoint written by fuzz_make_seeds. docs/testing.md.
#include <cstddef>
#include <cstdint>
#include <exception>

#include "dem/io/checkpointFile.hpp"
#include "tests/fuzz/fuzzInput.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static wetgran::fuzz::InputFile input(".h5");
  const auto& path = input.write(data, size);
  try {
    (void)wetgran::dem::io::readCheckpoint(path.string());
  } catch (const std::exception&) {
    // refused with a message naming the file
  }
  return 0;
}
