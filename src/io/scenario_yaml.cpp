// quadtwist — the YAML layer under parse_scenario (scenario_sections.hpp): merging over the
// defaults, duplicate keys, document counting, and `--set` paths into lists.
#include <fmt/format.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <optional>
#include <sstream>
#include <string_view>

#include "quadtwist/io/scenario_io.hpp"
#include "quadtwist/io/schema.hpp"
#include "scenario_sections.hpp"

namespace quadtwist::detail {

/// Deep merge: maps merge key by key, everything else replaces (docs/scenario-reference.md).
YAML::Node merged(const YAML::Node& base, const YAML::Node& over) {
  if (!base.IsMap() || !over.IsMap()) return YAML::Clone(over);
  YAML::Node out(YAML::NodeType::Map);
  for (const auto& kv : base) out[kv.first.Scalar()] = YAML::Clone(kv.second);
  for (const auto& kv : over) {
    const std::string key = kv.first.Scalar();
    const YAML::Node b = base[key];
    out[key] = b ? merged(b, kv.second) : YAML::Clone(kv.second);
  }
  return out;
}

void merge_into(YAML::Node& base, const YAML::Node& over) {
  for (const auto& kv : over) {
    const std::string key = kv.first.Scalar();
    const YAML::Node& cbase = base;  // a const lookup adds no key
    YAML::Node b = cbase[key];
    if (b && b.IsMap() && kv.second.IsMap()) {
      merge_into(b, kv.second);  // b is a handle on the node inside `base`
    } else {
      base[key] = YAML::Clone(kv.second);
    }
  }
}

/// YAML 1.2 forbids a repeated key; yaml-cpp keeps both and reads the first, so a silently
/// ignored value would result. It is an error instead.
void check_duplicates(const YAML::Node& n, const std::string& path, const std::string& source,
                      std::size_t& budget, int depth) {
  // A scenario has a few hundred nodes; YAML aliases can expand a small file exponentially
  // ("billion laughs"), so the walk is capped. An anchor may even hold an alias of itself
  // (`a: &a [*a]`, a cycle) and yaml-cpp nests up to 2000 levels: the depth is capped too,
  // before the recursion overflows the stack (found by fuzzing, docs/fuzzing.md).
  if (budget == 0) {
    throw InputError(source, path, "too many YAML nodes (more than 100000; nested aliases?)");
  }
  if (depth > 64) {
    throw InputError(source, path, "nested more than 64 levels deep (a recursive alias?)");
  }
  --budget;
  if (n.IsMap()) {
    std::vector<std::string> seen;
    for (const auto& kv : n) {
      const std::string key = kv.first.Scalar();
      const std::string full = path.empty() ? key : path + "." + key;
      for (const std::string& s : seen) {
        if (s == key) {
          throw InputError(source, full,
                           fmt::format("duplicate key (line {})", kv.first.Mark().line + 1));
        }
      }
      seen.push_back(key);
      check_duplicates(kv.second, full, source, budget, depth + 1);
    }
  } else if (n.IsSequence()) {
    for (std::size_t i = 0; i < n.size(); ++i) {
      check_duplicates(n[i], fmt::format("{}[{}]", path, i), source, budget, depth + 1);
    }
  }
}

/// Counts the YAML documents of `text` without building them. yaml-cpp 0.7 never consumes a
/// ',' at the document level (", " or "- a\n,"): LoadAll then returns empty documents at that
/// place forever, allocating until memory runs out (found by fuzzing, docs/fuzzing.md). A
/// document starting where the previous one did is reported as a parser error instead.
std::size_t count_documents(const std::string& text) {
  struct Counter : YAML::EventHandler {
    std::size_t docs = 0;
    std::optional<YAML::Mark> stuck, last;
    void OnDocumentStart(const YAML::Mark& m) override {
      if (last && last->pos == m.pos) stuck = m;
      last = m;
      ++docs;
    }
    void OnDocumentEnd() override {}
    void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
    void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
    void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t,
                  const std::string&) override {}
    void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                         YAML::EmitterStyle::value) override {}
    void OnSequenceEnd() override {}
    void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                    YAML::EmitterStyle::value) override {}
    void OnMapEnd() override {}
  } counter;
  std::istringstream in(text);
  YAML::Parser parser(in);
  while (parser.HandleNextDocument(counter)) {
    if (counter.stuck) {
      const auto pos = static_cast<std::size_t>(std::max(counter.stuck->pos, 0));
      throw YAML::ParserException(
          *counter.stuck,
          fmt::format("unexpected '{}'", printable(pos < text.size() ? text.substr(pos, 1) : "")));
    }
  }
  return counter.docs;
}

YAML::Node load_yaml(const std::string& text, const std::string& source) {
  YAML::Node n;
  try {
    const std::size_t docs = count_documents(text);
    if (docs > 1) {
      throw InputError(source, "", fmt::format("holds {} YAML documents; a scenario is one", docs));
    }
    n = docs == 0 ? YAML::Node() : YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw InputError(source, "",
                     fmt::format("malformed YAML at line {}, column {}: {}", e.mark.line + 1,
                                 e.mark.column + 1, e.msg));
  }
  std::size_t budget = 100000;
  check_duplicates(n, "", source, budget);
  return n;
}

YAML::Node cached_yaml(const std::string& text, const std::string& source) {
  struct Entry {
    bool used = false;
    std::string text, source;
    YAML::Node node;
  };
  constexpr std::size_t kEntries = 4;
  thread_local std::array<Entry, kEntries> cache;
  thread_local std::size_t next = 0;
  for (const Entry& e : cache) {
    if (e.used && e.text == text && e.source == source) return e.node;
  }
  YAML::Node n = load_yaml(text, source);  // throws on bad input: nothing is cached
  Entry& e = cache[next];
  next = (next + 1) % kEntries;
  e.used = true;
  e.text = text;
  e.source = source;
  e.node = n;
  return n;
}

namespace {
/// `-?D+(.D+)?([eE][-+]?D+)?` (D a decimal digit): a number YAML keeps as a plain scalar.
bool plain_number(std::string_view s) noexcept {
  std::size_t i = 0;
  auto digits = [&] {
    const std::size_t from = i;
    while (i < s.size() && s[i] >= '0' && s[i] <= '9') ++i;
    return i > from;
  };
  if (i < s.size() && s[i] == '-') ++i;
  if (!digits()) return false;
  if (i < s.size() && s[i] == '.') {
    ++i;
    if (!digits()) return false;
  }
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    if (i < s.size() && (s[i] == '-' || s[i] == '+')) ++i;
    if (!digits()) return false;
  }
  return i == s.size();
}
/// `[A-Za-z_][A-Za-z0-9_]*` other than YAML's null words.
bool plain_word(std::string_view s) noexcept {
  auto alpha = [](char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; };
  if (s.empty() || !alpha(s[0])) return false;
  for (const char c : s) {
    if (!alpha(c) && !(c >= '0' && c <= '9')) return false;
  }
  return s != "null" && s != "Null" && s != "NULL";
}
}  // namespace

std::optional<YAML::Node> plain_value(std::string_view value) {
  if (plain_number(value) || plain_word(value)) return YAML::Node(std::string(value));
  if (value.size() < 3 || value.front() != '[' || value.back() != ']') return std::nullopt;
  YAML::Node seq(YAML::NodeType::Sequence);
  std::string_view rest = value.substr(1, value.size() - 2);
  while (true) {
    const std::size_t comma = rest.find(',');
    std::string_view item = rest.substr(0, comma);
    while (!item.empty() && item.front() == ' ') item.remove_prefix(1);
    while (!item.empty() && item.back() == ' ') item.remove_suffix(1);
    if (!plain_number(item)) return std::nullopt;
    seq.push_back(YAML::Node(std::string(item)));
    if (comma == std::string_view::npos) break;
    rest = rest.substr(comma + 1);
  }
  seq.SetStyle(YAML::EmitterStyle::Flow);
  return seq;
}

/// Whether `--set KEY=…` may address `key`: a key or section of the schema, with list
/// indices (`faults[0].scale`), or a whole element of a list of maps (`faults[0]`).
bool settable(const std::string& key) {
  // A schema path with its `[i]` placeholder is not an element (`faults[0].type` is).
  if (key.find("[i]") != std::string::npos) return false;
  if (find_key(key) != nullptr) return true;
  if (key.empty() || key.back() != ']') return false;
  const std::size_t br = key.rfind('[');
  if (br == std::string::npos || br + 2 >= key.size() ||
      key.substr(br + 1, key.size() - br - 2).find_first_not_of("0123456789") !=
          std::string::npos) {
    return false;
  }
  const KeyInfo* list = find_key(key.substr(0, br));
  return list != nullptr && list->type == KeyType::kList;
}

ListElement list_element(const std::vector<std::string>& parts) {
  ListElement le;
  bool found = false;
  for (const std::string& p : parts) {
    const std::size_t br = p.find('[');
    if (found) {
      le.rest.push_back(p);
    } else if (br != std::string::npos) {
      le.list_path.push_back(p.substr(0, br));
      // settable() checked the digits; a huge index is caught as out of range below.
      const std::string digits = p.substr(br + 1, p.size() - br - 2);
      le.index = digits.size() > 6 ? std::size_t{1000000} : std::stoul(digits);
      found = true;
    } else {
      le.list_path.push_back(p);
    }
  }
  for (const std::string& p : le.list_path) le.list_key += (le.list_key.empty() ? "" : ".") + p;
  return le;
}

/// The list at `le.list_path` of `root` (of the defaults when `root` does not give it),
/// with element `le.index` set to `value` at `le.rest`. The index may be the list's length:
/// the element is appended.
YAML::Node with_element(const YAML::Node& root, const ListElement& le, const YAML::Node& value,
                        const std::string& source, const std::string& key) {
  // The node at le.list_path, or nothing (an undefined node) when a map on the way lacks it.
  auto walk = [&](const YAML::Node& start, YAML::Node& out) {
    YAML::Node n = start;
    for (const std::string& p : le.list_path) {
      const YAML::Node& c = n;
      if (!c.IsMap() || !c[p]) return false;
      n.reset(c[p]);
    }
    out.reset(n);
    return true;
  };
  YAML::Node list;
  if (!walk(YAML::Clone(root), list)) {
    walk(YAML::Load(to_yaml(Scenario{})), list);  // the default list
  }
  if (!list || list.IsNull()) list = YAML::Node(YAML::NodeType::Sequence);
  if (!list.IsSequence()) {
    throw InputError(source, le.list_key,
                     fmt::format("expected a list, got {}", describe_node(list)));
  }
  if (le.index > list.size()) {
    throw InputError(
        source, key,
        fmt::format("index {} is out of range: '{}' has {} element{} (the next "
                    "index, {}, appends one)",
                    le.index, le.list_key, list.size(), list.size() == 1 ? "" : "s", list.size()));
  }
  YAML::Node tree = value;
  for (auto it = le.rest.rbegin(); it != le.rest.rend(); ++it) {
    YAML::Node m(YAML::NodeType::Map);
    m[*it] = tree;
    tree.reset(m);
  }
  YAML::Node out(YAML::NodeType::Sequence);
  for (std::size_t i = 0; i < list.size(); ++i) {
    if (i != le.index) {
      out.push_back(YAML::Clone(list[i]));
    } else {  // a whole element replaces it; a field merges into it
      out.push_back(le.rest.empty() ? YAML::Clone(tree) : merged(list[i], tree));
    }
  }
  if (le.index == list.size()) out.push_back(YAML::Clone(tree));
  return out;
}

}  // namespace quadtwist::detail
