// quadtwist — built-in presets (docs/scenario-reference.md), compiled into the binary.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace quadtwist {

struct Preset {
  std::string_view name;
  std::string_view description;
  std::string_view yaml;  ///< overrides over the defaults
};

[[nodiscard]] const std::vector<Preset>& presets();
[[nodiscard]] std::optional<Preset> find_preset(std::string_view name);

}  // namespace quadtwist
