// quadtwist — internal: a resolved scenario as a tree of YAML nodes with their layout
// (docs/metrics.md#summaryjson), rendered once as the re-runnable
// `scenario.yaml` text and once as the `scenario` object of `summary.json`. Not installed.
//
// The printer (scenario_print.cpp, scenario_layers.cpp, scenario_faults.cpp) builds the tree;
// to_yaml renders it, and the JSON is built from the same tree without writing and reading
// YAML text. A scalar's JSON is what a YAML reader makes of its text: a plain scalar that
// reads whole as an integer is an integer (beyond int64, an unsigned integer), else as a
// number a double, `null` is null, any other word a string; a quoted scalar is its string.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "quadtwist/sim/scenario.hpp"

namespace quadtwist::detail {

struct YEntry;

struct YNode {
  enum class Kind { kPlain, kQuoted, kMap, kList };
  Kind kind = Kind::kPlain;
  /// Maps and lists: on one line (`{a: 1, b: [1, 2]}`) instead of one entry per line.
  bool flow = false;
  std::string text;  ///< kPlain: as written (a number, a word, `null`); kQuoted: the string
  std::vector<YEntry> entries;  ///< kMap, in order (a struct: std::pair needs complete types)
  std::vector<YNode> items;     ///< kList
  std::string comment;          ///< written after the entry on its line: `key: value  # comment`
  std::string note;             ///< a comment line written before the entry (block maps)

  /// Appends `key: value` to a map; returns the value, for chaining notes and comments.
  YNode& add(std::string key, YNode value);
};

struct YEntry {
  std::string key;
  YNode value;
};

/// A plain scalar: a number as the shortest text that reads back to the same double.
[[nodiscard]] YNode plain(std::string text);
[[nodiscard]] YNode number(double v);
[[nodiscard]] YNode quoted(std::string text);
/// Maps and lists; `flow` puts them on one line.
[[nodiscard]] YNode map(bool flow);
[[nodiscard]] YNode list(bool flow);

/// The tree as block YAML: the top level's entries at column 0, a block map's entries two
/// columns further in, a block list's items as `- ` lines, an empty block list as `[]`.
[[nodiscard]] std::string render_yaml(const YNode& root);
/// The tree as JSON (the scalar rule above; a map's keys in nlohmann::json's sorted order).
[[nodiscard]] nlohmann::json to_json(const YNode& root);
/// The rule alone, for one plain scalar's text.
[[nodiscard]] nlohmann::json plain_scalar_json(const std::string& text);

/// Every key of a resolved scenario, in the order `quadtwist show` prints it
/// (scenario_print.cpp; its realistic-world sections from scenario_layers.cpp and
/// scenario_faults.cpp). to_yaml(sc) is render_yaml(scenario_tree(sc)).
[[nodiscard]] YNode scenario_tree(const Scenario& sc);

}  // namespace quadtwist::detail
