// libFuzzer harness: scenario YAML text → parse_scenario. Bad input must throw InputError;
// any other exception escapes and crashes the harness (a bug). See docs/fuzzing.md.
#include <cstddef>
#include <cstdint>
#include <string>

#include "quadtwist/io/scenario_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)quadtwist::parse_scenario(text, "<fuzz>");
  } catch (const quadtwist::InputError&) {
  }
  return 0;
}
