// quadtwist — shared by the libFuzzer harnesses (tests/fuzz/) and the regression test
// (tests/io/fuzz_regression_test.cpp): how a fuzz input becomes a parse_scenario call, and the
// round-trip property. See docs/fuzzing.md.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "quadtwist/io/presets.hpp"
#include "quadtwist/io/scenario_io.hpp"

namespace quadtwist::fuzz {

/// A --set input: `BASE\n%%\nKEY=VALUE\nKEY=VALUE...`. BASE is a preset name or scenario
/// YAML; without a `%%` line every line is an override over the `paper` preset. At most
/// kMaxOverrides overrides are applied (later lines are ignored).
struct SetInput {
  std::string base_yaml;
  std::vector<std::string> overrides;
};

inline constexpr std::size_t kMaxOverrides = 8;

[[nodiscard]] inline std::vector<std::string> split_lines(std::string_view text) {
  std::vector<std::string> lines;
  while (!text.empty()) {
    const auto nl = text.find('\n');
    lines.emplace_back(text.substr(0, nl));
    if (nl == std::string_view::npos) break;
    text.remove_prefix(nl + 1);
  }
  return lines;
}

[[nodiscard]] inline std::string preset_yaml(std::string_view name) {
  if (auto p = find_preset(name)) return std::string(p->yaml);
  return std::string(find_preset("paper")->yaml);
}

[[nodiscard]] inline SetInput decode_set_input(std::string_view text) {
  SetInput in;
  std::string_view sets = text;
  const auto sep = text.starts_with("%%\n") ? 0 : text.find("\n%%\n");
  if (sep == std::string_view::npos) {
    in.base_yaml = preset_yaml("paper");
  } else {
    const std::string_view base = text.substr(0, sep);
    in.base_yaml = find_preset(base) ? preset_yaml(base) : std::string(base);
    sets = text.substr(sep == 0 ? 3 : sep + 4);
  }
  for (std::string& line : split_lines(sets)) {
    if (in.overrides.size() == kMaxOverrides) break;
    in.overrides.push_back(std::move(line));
  }
  return in;
}

/// The round-trip property: `to_yaml(sc)` parses again, to a scenario printing the same YAML.
/// Returns the violation, if any.
[[nodiscard]] inline std::optional<std::string> roundtrip_violation(const Scenario& sc) {
  const std::string first = to_yaml(sc);
  std::string second;
  try {
    second = to_yaml(parse_scenario(first, "<to_yaml output>"));
  } catch (const InputError& e) {
    return "to_yaml output does not parse: " + std::string(e.what()) + "\n--- to_yaml:\n" + first;
  }
  if (first != second) {
    return "to_yaml output parses to a different scenario\n--- first:\n" + first + "--- second:\n" +
           second;
  }
  return std::nullopt;
}

}  // namespace quadtwist::fuzz
