// libFuzzer harness: the round-trip property. When scenario YAML parses, to_yaml of the result
// must parse again and print the same YAML (abort otherwise). See docs/fuzzing.md.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "fuzz/fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  quadtwist::Scenario sc;
  try {
    sc = quadtwist::parse_scenario(text, "<fuzz>");
  } catch (const quadtwist::InputError&) {
    return 0;
  }
  if (auto violation = quadtwist::fuzz::roundtrip_violation(sc)) {
    std::fprintf(stderr, "%s\n", violation->c_str());
    std::abort();
  }
  return 0;
}
