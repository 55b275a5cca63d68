// libFuzzer target: the run configuration reader (dem/config/configReader: TOML
// syntax, keys, types, ranges, the rules of configRules). The input is read as if it
// were a file in cases/dem/, so `base = "quick.toml"` reaches the shipped presets.
// Seeds: cases/dem/*.toml and cases/dem/validation/*.toml. docs/testing.md.
#include <cstddef>
#include <cstdint>
#include <exception>
#include <string>

#include "dem/config/configReader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string label = std::string(WETGRAN_SOURCE_DIR) + "/cases/dem/fuzz.toml";
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)wetgran::dem::configFromText(text, label);
  } catch (const std::exception&) {
    // refused with a message (ConfigError, or an unreadable base file)
  }
  return 0;
}
