// libFuzzer target: the rheometer CSV reader (rheology/readers/rheometerCsv) and the
// grouping by external pressure that every fit of rheometer data does next.
// Seeds: cases/rheometer/*.csv. docs/testing.md.
#include <cstddef>
#include <cstdint>
#include <exception>

#include "rheology/readers/rheometerCsv.hpp"
#include "tests/fuzz/fuzzInput.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static wetgran::fuzz::InputFile input(".csv");
  const auto& path = input.write(data, size);
  try {
    (void)wetgran::rheology::looksLikeRheometerCsv(path);
    const auto rows = wetgran::rheology::readRheometerCsv(path);
    (void)wetgran::rheology::groupByPressure(rows, 0.02);
  } catch (const std::exception&) {
    // refused with a message: what the reader is for
  }
  return 0;
}
