// libFuzzer harness: `--set KEY=VALUE` overrides over a preset or a scenario (input format:
// fuzz_input.hpp). Bad input must throw InputError; when the result parses it must also
// round-trip through to_yaml. See docs/fuzzing.md.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "fuzz/fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto in = quadtwist::fuzz::decode_set_input({reinterpret_cast<const char*>(data), size});
  try {
    const quadtwist::Scenario sc = quadtwist::parse_scenario(in.base_yaml, "<fuzz>", in.overrides);
    if (auto violation = quadtwist::fuzz::roundtrip_violation(sc)) {
      std::fprintf(stderr, "%s\n", violation->c_str());
      std::abort();
    }
  } catch (const quadtwist::InputError&) {
  }
  return 0;
}
