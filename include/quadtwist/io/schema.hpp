// quadtwist — the scenario keys, declared once (docs/scenario-reference.md scenario files,
// docs/realistic-world.md#rotors-and-motors actuators, docs/realistic-world.md#sensors sensors,
// docs/campaigns.md campaigns address keys by path).
//
// Every key a scenario file may hold is one KeyInfo of `scenario_keys()`: its dotted path,
// type, unit, default, valid range, the condition under which it applies and a one-line
// doc. The parser takes its allowed keys, range checks and enum words from this table;
// `--set` and campaign `vary` resolve paths through it; `quadtwist show --keys` prints it
// and docs/scenario-reference.md's key table is generated from it. A new key is added here
// (and read into its struct in src/io/scenario_sections.cpp or scenario_layers.cpp).
//
// Paths. Maps nest with dots (`wind.turbulence.w20`); an element of a list of maps is `[i]`
// (`disturbance[i].amplitude`, `wind.gusts[i].rise`), and `--set`, campaign `vary` and tune
// parameters address an element by its index (`faults[0].effectiveness`); a vector key is one
// key (`vehicle.inertia`), its elements `KEY[j]` are addressed by the callers (campaign
// `vary`, tune parameters).
//
// Stable API (used by `quadtwist tune` as well): find_key, scenario_keys, nearest_key,
// check_range, KeyInfo and KeyRange. Their names and meanings do not change.
#pragma once

#include <limits>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace quadtwist {

enum class KeyType {
  kNumber,   ///< a finite double (`.nan`, `.inf` rejected)
  kInteger,  ///< a positive integer (substeps, output.decimation)
  kSeed,     ///< an unsigned 64-bit integer written with digits only
             ///< (docs/realistic-world.md#random-numbers)
  kBool,     ///< true | false (no key uses it yet)
  kString,   ///< free text (valid UTF-8)
  kEnum,     ///< one word of KeyInfo::allowed
  kVector,   ///< exactly KeyInfo::size numbers (or one number when scalar_ok)
  kSection,  ///< a map of further keys
  kList,     ///< a list; of maps when keys `PATH[i].…` exist
};

/// The valid interval of a number, or of every element of a vector:
/// lower ≤ v (lower < v when lower_open), v ≤ upper (v < upper when upper_open).
struct KeyRange {
  double lower = -std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();
  bool lower_open = false;
  bool upper_open = false;
  /// How the interval is written when both ends are finite, e.g. "(0, 1) (eq. 9)",
  /// "(0, pi/2] rad"; empty = generated from the ends.
  std::string_view text = {};

  [[nodiscard]] constexpr bool has_lower() const {
    return lower > -std::numeric_limits<double>::infinity();
  }
  [[nodiscard]] constexpr bool has_upper() const {
    return upper < std::numeric_limits<double>::infinity();
  }
  [[nodiscard]] constexpr bool bounded() const { return has_lower() || has_upper(); }
};

/// One scenario key. Fields in declaration order (the table uses designated initializers).
struct KeyInfo {
  std::string_view path;  ///< dotted, `[i]` for an element of a list of maps
  KeyType type = KeyType::kNumber;
  int size = 0;            ///< kVector: the number of elements
  bool scalar_ok = false;  ///< kVector: one number sets every element
  bool nullable = false;   ///< `null` means absent (the default applies)
  std::string_view unit = {};
  /// The default as YAML: the `paper` preset's resolved value (or, for a key of another
  /// reference/yaw/term type, that type's default). Empty: none (see default_note).
  std::string_view default_value = {};
  std::string_view default_note = {};  ///< e.g. "= vehicle.drag when absent"
  KeyRange range = {};
  std::string_view rule = {};        ///< a further rule checked across keys, for the docs
  std::string_view allowed = {};     ///< kEnum: the words, ", "-separated, in message order
  std::string_view noun = {};        ///< kEnum: "controller type" → "unknown controller type 'x'"
  std::string_view components = {};  ///< kVector: element names for messages
  /// The key applies when the key `when` (a path) has one of `when_values` (" "-separated).
  /// `exclusive`: elsewhere the key is an error (reference, yaw and term types); otherwise it
  /// is accepted and unused (controller keys of other controller types,
  /// docs/scenario-reference.md).
  std::string_view when = {};
  std::string_view when_values = {};
  bool exclusive = false;
  std::string_view doc = {};
};

/// Every scenario key, sections before their keys, in the order the parser lists them.
[[nodiscard]] std::span<const KeyInfo> scenario_keys();

/// The key at `path`, or nullptr. List indices may be concrete (`disturbance[2].omega` finds
/// `disturbance[i].omega`); a vector element (`vehicle.inertia[0]`) is not a key.
[[nodiscard]] const KeyInfo* find_key(std::string_view path);

/// The closest scenario key to `path` by edit distance ("" when none is close), among the
/// keys `accept` admits (all keys when null).
[[nodiscard]] std::string nearest_key(std::string_view path,
                                      bool (*accept)(const KeyInfo&) = nullptr);

/// The closest of `candidates` to `word` by edit distance; "" when none is within
/// max(3, |word|/3) edits.
[[nodiscard]] std::string nearest(const std::string& word,
                                  const std::vector<std::string>& candidates);

/// Why `value` violates the range of `key` (and, for kInteger/kSeed, integrality), or
/// nullopt when it is valid. `element` ≥ 0 names the axis of a 6-vector element. The reason
/// is the text after "FILE: KEY: ", e.g. "must be positive, got -1" or
/// "must lie in (0, 1) (eq. 9), got 1". Cross-key rules (KeyInfo::rule) are not checked.
[[nodiscard]] std::optional<std::string> check_range(const KeyInfo& key, double value,
                                                     int element = -1);

/// Whether a campaign may vary the key: a number, an integer or a vector of numbers (also in
/// a list of maps, addressed by index: `faults[0].effectiveness`). The seed is refused by
/// the callers (docs/campaigns.md).
[[nodiscard]] bool is_numeric_key(const KeyInfo& key);

/// The direct child names of section `path` ("" = the top level) in table order; with
/// `selector` (the value of the section's own type key) only those that apply to it.
[[nodiscard]] std::vector<std::string_view> child_keys(std::string_view path,
                                                       std::string_view selector = {});

/// The words of a kEnum key.
[[nodiscard]] std::vector<std::string_view> enum_words(const KeyInfo& key);

[[nodiscard]] std::string_view to_string(KeyType t);

/// The key table as `quadtwist show --keys` prints it: "text" (aligned columns) or "md"
/// (one Markdown table per top-level section, as in docs/scenario-reference.md).
[[nodiscard]] std::string keys_table(std::string_view format);

}  // namespace quadtwist
