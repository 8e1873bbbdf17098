// libFuzzer harness: tuning YAML text → parse_tuning (docs/tuning.md). Bad input must throw
// InputError; any other exception escapes and crashes the harness (a bug). Parsing a tuning
// file validates every drawn flight of its evaluation and validation sets, which takes a
// time linear in `flights` by design; inputs asking for more than 16 flights anywhere are
// therefore skipped, so the fuzzer spends its time on the parser, not on long validations.
// See docs/fuzzing.md.
#include <cctype>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "quadtwist/io/scenario_io.hpp"
#include "quadtwist/tune/tune.hpp"

namespace {
/// Whether the text asks for more than 16 flights: some `flights` followed, after spaces,
/// quotes, braces or a colon, by a number above 64 (or one in another base than 10). A
/// textual scan: yaml-cpp itself must not be called on raw fuzz input outside the parser
/// (it never ends on some inputs, docs/fuzzing.md).
bool many_flights(const std::string& text) {
  for (std::size_t at = text.find("flights"); at != std::string::npos;
       at = text.find("flights", at + 1)) {
    std::size_t i = at + 7;
    while (i < text.size() &&
           std::string_view(" \t:'\"{[=").find(text[i]) != std::string_view::npos)
      ++i;
    if (i + 1 < text.size() && text[i] == '0' &&
        std::isalpha(static_cast<unsigned char>(text[i + 1])))
      return true;
    if (i < text.size() && (text[i] == '+' || text[i] == '.')) ++i;
    std::size_t digits = 0;
    long long v = 0;
    while (i < text.size() && std::isdigit(static_cast<unsigned char>(text[i])) && digits < 12) {
      v = v * 10 + (text[i] - '0');
      ++i;
      ++digits;
    }
    if (digits >= 12 || v > 16) return true;
    if (i < text.size() && (text[i] == 'e' || text[i] == 'E')) return true;  // 1e9
  }
  return false;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  if (many_flights(text)) return 0;
  try {
    (void)quadtwist::tune::parse_tuning(text, "<fuzz>", {});
  } catch (const quadtwist::InputError&) {
  }
  return 0;
}
