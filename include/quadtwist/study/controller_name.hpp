// quadtwist — controller names, the one parser for every place a controller is named
// (`run --controller`, `compare --controllers`, campaign and tuning files, `tune
// --controllers`, Python).
//
// A name is `TYPE[:ADAPTATION][+freeze]` (docs/controller.md#law-names):
//   - TYPE sets `controller.type` (one of the schema's words: astsmc, stsmc, smc, pid);
//   - `:ADAPTATION` sets `controller.adaptation` and is only allowed for astsmc;
//   - `+freeze` sets `controller.anti_windup: freeze`;
// every other controller key is the base scenario's. The name is applied as scenario
// overrides (`--set` strings), so the schema validates every value it sets, with its usual
// messages. The display name is the string as written; file and folder names replace every
// character outside [A-Za-z0-9_-] with `_`.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "quadtwist/io/scenario_io.hpp"

namespace quadtwist::study {

struct ControllerName {
  std::string name;        ///< as written: tables, legends, flights.csv, Python keys
  std::string type;        ///< controller.type
  std::string adaptation;  ///< controller.adaptation; empty: the base scenario's
  bool freeze = false;     ///< controller.anti_windup: freeze

  /// The scenario overrides the name stands for, as `--set KEY=VALUE` strings, in the
  /// order type, adaptation, anti-windup.
  [[nodiscard]] std::vector<std::string> overrides() const;
  /// The name as a file or folder name.
  [[nodiscard]] std::string file_name() const { return controller_file_name(name); }

  static std::string controller_file_name(std::string_view name);
};

/// The controller types, as the schema lists them ("astsmc, stsmc, smc, pid").
[[nodiscard]] std::string_view controller_types();
/// The controller types as a list, in the schema's order.
[[nodiscard]] std::vector<std::string> controller_type_list();

/// Parses a controller name; on bad input returns nullopt and sets `reason` to the text
/// after "FILE: KEY: ", e.g. "unknown controller 'astmc' (allowed: astsmc, stsmc, smc,
/// pid) (did you mean 'astsmc'?)".
[[nodiscard]] std::optional<ControllerName> parse_controller_name(std::string_view text,
                                                                  std::string& reason);

/// Parses a controller name or throws InputError(file, key, reason).
[[nodiscard]] ControllerName parse_controller_name(std::string_view text, const std::string& file,
                                                   const std::string& key);

/// Parses a list of names (each must be new: "'X' is given twice") or throws
/// InputError(file, key, reason).
[[nodiscard]] std::vector<ControllerName> parse_controller_names(
    const std::vector<std::string>& texts, const std::string& file, const std::string& key);

/// The resolved scenario `base` flown by controller `n`: its overrides applied over the
/// base (a plain type only switches `controller.type`; every other controller key stays).
[[nodiscard]] LoadedScenario with_controller(const LoadedScenario& base, const ControllerName& n);

}  // namespace quadtwist::study
