// quadtwist — internal to src/campaign and src/tune: the contenders of a campaign or tuning
// file (docs/campaigns.md#contenders) and the `set:` map of scenario overrides on a file's
// base (docs/campaigns.md#base-overrides). Not installed.
//
// A contender is a law name `TYPE[:ADAPTATION][+freeze]` (docs/controller.md#law-names) or a
// map `{name: LABEL, set: {controller.KEY: VALUE, ...}}`. A labelled contender stands for
// the --set lines: the label's own law-name overrides when the label is itself a law name,
// then its `set` in file order; every other key is the base scenario's.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "../detail/yaml_reader.hpp"

namespace quadtwist::campaign {

struct Contender {
  std::string name;               ///< the label, or the law name as written
  bool labelled = false;          ///< given as a map
  std::vector<std::string> sets;  ///< labelled: the --set lines it stands for
};

/// `KEY=VALUE` lines of a map of scenario overrides (values as YAML flow text), in file
/// order. With `controller_only`, every key must be `controller.*` (bad input naming
/// `key.KEY` otherwise).
[[nodiscard]] std::vector<std::string> override_lines(const detail::Reader& r, const YAML::Node& n,
                                                      const std::string& key, bool controller_only);

/// Reads one contender at `key` (a string or a map). A map's lines are checked over the
/// base (`base_text` from `base_source` with `base_sets`): a failure names
/// `key.set.<scenario key>`.
[[nodiscard]] Contender read_contender(const detail::Reader& r, const YAML::Node& n,
                                       const std::string& key, const std::string& base_text,
                                       const std::string& base_source,
                                       const std::vector<std::string>& base_sets);

/// Checks a list of contenders: names unique, and file names (every character outside
/// [A-Za-z0-9_-] replaced by `_`) unique. `keys[i]` names contender i in errors.
void check_contenders(const detail::Reader& r, const std::vector<Contender>& cs,
                      const std::vector<std::string>& keys);

/// Checks the base `set:` lines over the base scenario: a failure names `key.<scenario key>`.
void check_base_sets(const detail::Reader& r, const std::vector<std::string>& lines,
                     const std::string& key, const std::string& base_text,
                     const std::string& base_source);

}  // namespace quadtwist::campaign
