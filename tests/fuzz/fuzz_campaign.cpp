// libFuzzer harness: campaign YAML text → parse_campaign (docs/campaigns.md). Bad input must throw
// InputError; any other exception escapes and crashes the harness (a bug). Every flight's
// drawn scenario is validated too when the campaign is small (≤ 16 flights × controllers ×
// sweep points, docs/campaigns.md#envelopes),
// so the draws and the validation of drawn values are fuzzed without the run time of a
// large campaign. See docs/fuzzing.md.
#include <cstddef>
#include <cstdint>
#include <string>

#include "quadtwist/campaign/campaign.hpp"
#include "quadtwist/io/scenario_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const auto c = quadtwist::campaign::parse_campaign(text, "<fuzz>", {}, false);
    if (c.flights * static_cast<std::int64_t>(c.controllers.size()) *
            static_cast<std::int64_t>(quadtwist::campaign::sweep_points(c).size()) <=
        16) {
      (void)quadtwist::campaign::parse_campaign(text, "<fuzz>", {}, true);
    }
  } catch (const quadtwist::InputError&) {
  }
  return 0;
}
