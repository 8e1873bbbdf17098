// quadtwist — scenario files (docs/scenario-reference.md): load, merge over the defaults, validate,
// print.
//
// A scenario is one YAML map; every key has a default (the `paper` preset), so `{}` is
// valid. Maps merge key by key over the defaults; lists and scalars replace. Changing
// `reference.type` or `reference.yaw.type` starts from that type's defaults. Unknown keys
// are an error. Controller keys that belong to another controller type are accepted and
// unused. Every violation throws InputError naming the file, the key and the reason.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "quadtwist/sim/scenario.hpp"

namespace quadtwist {

/// Bad input: the CLI prints `what()` on one line and exits with code 2.
class InputError : public std::runtime_error {
 public:
  InputError(std::string file, std::string key, std::string reason);
  [[nodiscard]] const std::string& file() const noexcept { return file_; }
  [[nodiscard]] const std::string& key() const noexcept { return key_; }
  [[nodiscard]] const std::string& reason() const noexcept { return reason_; }

 private:
  std::string file_, key_, reason_;
};

struct LoadedScenario {
  Scenario scenario;
  std::string source;  ///< file path, "<stdin>" or "preset <name>"
  std::string name;    ///< scenario name (file stem, preset name or `name:` key)
};

/// Parses YAML text over the defaults, applies `--set KEY=VALUE` overrides (dotted paths,
/// values parsed as YAML) and validates. `source` names the text in error messages.
[[nodiscard]] Scenario parse_scenario(const std::string& yaml_text, const std::string& source,
                                      const std::vector<std::string>& overrides = {});

/// SCENARIO is a YAML path, "-" for standard input, or a preset name (docs/scenario-reference.md).
[[nodiscard]] LoadedScenario load_scenario(const std::string& spec,
                                           const std::vector<std::string>& overrides = {});

/// The fully resolved scenario as YAML, re-runnable as is (doubles round-trip exactly).
[[nodiscard]] std::string to_yaml(const Scenario& sc);

}  // namespace quadtwist
