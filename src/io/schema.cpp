// quadtwist — the scenario keys, declared once: lookup, ranges and the printed table
// (docs/scenario-reference.md; the table itself is schema_table.inc).
#include "quadtwist/io/schema.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <unordered_map>

#include "quadtwist/types.hpp"

namespace quadtwist {

namespace {

#include "schema_table.inc"

/// Whether the list at `list` (a normalized path) declares its elements as keys (`LIST[i]`).
bool element_keys(const std::string& list) {
  const std::string k = list + "[i]";
  for (const KeyInfo& key : kKeys) {
    if (key.path == k) return true;
  }
  return false;
}

/// `disturbance[3].omega` → `disturbance[i].omega`: a list index followed by a key. A
/// trailing index (a vector element) is left as it is, so it finds no key — unless the list
/// declares its elements as keys (`wind.profile.values[2]` → `wind.profile.values[i]`).
std::string normalized(std::string_view path) {
  std::string out;
  out.reserve(path.size());
  std::size_t i = 0;
  while (i < path.size()) {
    if (path[i] == '[') {
      const std::size_t close = path.find(']', i);
      // `[N].` inside a path, or a trailing `[N]` when the list's elements are keys themselves
      // (wind.profile.values[i]).
      const bool inner =
          close != std::string_view::npos && close + 1 < path.size() && path[close + 1] == '.';
      const bool trailing =
          close != std::string_view::npos && close + 1 == path.size() && element_keys(out);
      if (close != std::string_view::npos && close > i + 1 && (inner || trailing) &&
          path.substr(i + 1, close - i - 1).find_first_not_of("0123456789") ==
              std::string_view::npos) {
        out += "[i]";
        i = close + 1;
        continue;
      }
    }
    out += path[i++];
  }
  return out;
}

const std::unordered_map<std::string_view, const KeyInfo*>& index() {
  static const auto kIndex = [] {
    std::unordered_map<std::string_view, const KeyInfo*> m;
    for (const KeyInfo& k : kKeys) m.emplace(k.path, &k);
    return m;
  }();
  return kIndex;
}

std::string_view parent_of(std::string_view path) {
  const std::size_t dot = path.rfind('.');
  return dot == std::string_view::npos ? std::string_view() : path.substr(0, dot);
}

std::string num(double v) { return fmt::format("{}", v); }

bool in_words(std::string_view words, std::string_view w) {
  std::size_t pos = 0;
  while (pos <= words.size()) {
    const std::size_t sp = words.find(' ', pos);
    if (words.substr(pos, sp == std::string_view::npos ? std::string_view::npos : sp - pos) == w)
      return true;
    if (sp == std::string_view::npos) break;
    pos = sp + 1;
  }
  return false;
}

}  // namespace

std::span<const KeyInfo> scenario_keys() { return kKeys; }

const KeyInfo* find_key(std::string_view path) {
  const auto& idx = index();
  if (auto it = idx.find(path); it != idx.end()) return it->second;
  if (path.find('[') == std::string_view::npos) return nullptr;
  const std::string n = normalized(path);
  const auto it = idx.find(n);
  return it == idx.end() ? nullptr : it->second;
}

std::string nearest(const std::string& word, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t best_d = std::numeric_limits<std::size_t>::max();
  const std::size_t accept = std::max<std::size_t>(3, word.size() / 3);
  for (const std::string& c : candidates) {
    // The distance is at least the difference in length: a candidate farther than the
    // acceptance bound can never be the answer (and a very long word costs nothing).
    const std::size_t len_diff =
        word.size() > c.size() ? word.size() - c.size() : c.size() - word.size();
    if (len_diff > accept) continue;
    // Levenshtein distance, one row at a time.
    std::vector<std::size_t> prev(c.size() + 1), cur(c.size() + 1);
    std::iota(prev.begin(), prev.end(), 0);
    for (std::size_t i = 1; i <= word.size(); ++i) {
      cur[0] = i;
      for (std::size_t j = 1; j <= c.size(); ++j) {
        cur[j] = std::min(
            {prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (word[i - 1] == c[j - 1] ? 0u : 1u)});
      }
      std::swap(prev, cur);
    }
    if (prev[c.size()] < best_d) {
      best_d = prev[c.size()];
      best = c;
    }
  }
  return best_d <= accept ? best : std::string();
}

std::string nearest_key(std::string_view path, bool (*accept)(const KeyInfo&)) {
  std::vector<std::string> names;
  for (const KeyInfo& k : kKeys) {
    if (!accept || accept(k)) names.emplace_back(k.path);
  }
  return nearest(normalized(path), names);
}

std::optional<std::string> check_range(const KeyInfo& key, double v, int element) {
  const KeyRange& r = key.range;
  const std::string axis = element >= 0 && element < 6 && key.size == 6
                               ? fmt::format(" ({} axis)", kAxisNames[element])
                               : std::string();
  const bool integral = key.type == KeyType::kInteger || key.type == KeyType::kSeed;
  if (integral && v != std::floor(v)) {
    return fmt::format("must be an integer{}, got {}", axis, num(v));
  }
  const bool low_ok = !r.has_lower() || (r.lower_open ? v > r.lower : v >= r.lower);
  const bool high_ok = !r.has_upper() || (r.upper_open ? v < r.upper : v <= r.upper);
  if (low_ok && high_ok) return std::nullopt;
  if (r.has_lower() && r.has_upper()) {
    const std::string text = r.text.empty()
                                 ? fmt::format("{}{}, {}{}", r.lower_open ? '(' : '[', num(r.lower),
                                               num(r.upper), r.upper_open ? ')' : ']')
                                 : std::string(r.text);
    return fmt::format("must lie in {}{}, got {}", text, axis, num(v));
  }
  if (r.has_lower()) {
    if (integral && r.lower == 1.0 && !r.lower_open) {
      return fmt::format("must be a positive integer{}, got {}", axis, num(v));
    }
    if (r.lower == 0.0) {
      return fmt::format("must be {}{}, got {}", r.lower_open ? "positive" : "non-negative", axis,
                         num(v));
    }
    return fmt::format("must be {} {}{}, got {}", r.lower_open ? ">" : ">=", num(r.lower), axis,
                       num(v));
  }
  return fmt::format("must be {} {}{}, got {}", r.upper_open ? "<" : "<=", num(r.upper), axis,
                     num(v));
}

bool is_numeric_key(const KeyInfo& key) {
  const bool numeric =
      key.type == KeyType::kNumber || key.type == KeyType::kInteger || key.type == KeyType::kVector;
  return numeric;
}

std::vector<std::string_view> child_keys(std::string_view path, std::string_view selector) {
  // `disturbance[0]` is the section `disturbance[i]`.
  std::string section = normalized(std::string(path) + ".");
  section.pop_back();
  std::vector<std::string_view> out;
  for (const KeyInfo& k : kKeys) {
    if (parent_of(k.path) != section) continue;
    if (k.exclusive && !selector.empty() && !in_words(k.when_values, selector)) continue;
    out.push_back(section.empty() ? k.path : k.path.substr(section.size() + 1));
  }
  return out;
}

std::vector<std::string_view> enum_words(const KeyInfo& key) {
  std::vector<std::string_view> out;
  std::string_view rest = key.allowed;
  while (!rest.empty()) {
    const std::size_t comma = rest.find(", ");
    out.push_back(rest.substr(0, comma));
    if (comma == std::string_view::npos) break;
    rest = rest.substr(comma + 2);
  }
  return out;
}

std::string_view to_string(KeyType t) {
  switch (t) {
    case KeyType::kNumber:
      return "number";
    case KeyType::kInteger:
      return "integer";
    case KeyType::kSeed:
      return "seed";
    case KeyType::kBool:
      return "bool";
    case KeyType::kString:
      return "string";
    case KeyType::kEnum:
      return "enum";
    case KeyType::kVector:
      return "vector";
    case KeyType::kSection:
      return "map";
    case KeyType::kList:
      return "list";
  }
  return "?";
}

// Printing ---------------------------------------------------------------------------------

namespace {

/// The columns of one key, as `show --keys` and the reference print them.
struct Row {
  std::string path, type, unit, def, range, applies, doc;
};

std::string type_text(const KeyInfo& k) {
  std::string t;
  switch (k.type) {
    case KeyType::kVector:
      t = fmt::format("{}-vector", k.size);
      if (k.scalar_ok) t += " or number";
      break;
    case KeyType::kInteger:
      t = "integer";
      break;
    case KeyType::kSeed:
      t = "integer (64-bit)";
      break;
    case KeyType::kList:
      t = "list";
      for (const KeyInfo& e : kKeys) {
        if (e.path.starts_with(std::string(k.path) + "[i].")) t = "list of maps";
      }
      break;
    default:
      t = std::string(to_string(k.type));
  }
  if (k.nullable) t += " or null";
  return t;
}

std::string range_text(const KeyInfo& k, bool md) {
  std::string s;
  if (k.type == KeyType::kEnum) {
    for (std::string_view w : enum_words(k)) {
      if (!s.empty()) s += md ? " \\| " : " | ";
      s += md ? fmt::format("`{}`", w) : std::string(w);
    }
    return s;
  }
  const KeyRange& r = k.range;
  if (r.has_lower() && r.has_upper()) {
    s = r.text.empty() ? fmt::format("{}{}, {}{}", r.lower_open ? '(' : '[', num(r.lower),
                                     num(r.upper), r.upper_open ? ')' : ']')
                       : std::string(r.text);
  } else if (r.has_lower()) {
    s = fmt::format("{} {}", r.lower_open ? ">" : "≥", num(r.lower));
  } else if (r.has_upper()) {
    s = fmt::format("{} {}", r.upper_open ? "<" : "≤", num(r.upper));
  }
  if (!s.empty() && k.type == KeyType::kVector) s = "each " + s;
  if (!k.rule.empty()) s += (s.empty() ? "" : "; ") + std::string(k.rule);
  if (s.empty()) {
    s = k.type == KeyType::kSection || k.type == KeyType::kList ? "" : "any";
  }
  return s;
}

std::string applies_text(const KeyInfo& k) {
  if (k.when.empty()) return "";
  std::string vals;
  std::string_view rest = k.when_values;
  while (!rest.empty()) {
    const std::size_t sp = rest.find(' ');
    if (!vals.empty()) vals += ", ";
    vals += rest.substr(0, sp);
    if (sp == std::string_view::npos) break;
    rest = rest.substr(sp + 1);
  }
  return fmt::format("{} {}: {}", k.exclusive ? "only" : "used by", k.when, vals);
}

Row row(const KeyInfo& k, bool md) {
  Row r;
  r.path = md ? fmt::format("`{}`", k.path) : std::string(k.path);
  r.type = type_text(k);
  r.unit = k.unit.empty() ? "–" : std::string(k.unit);
  if (!k.default_value.empty() && !k.default_note.empty()) {
    r.def = fmt::format("{} ({})", k.default_value, k.default_note);
  } else if (!k.default_value.empty()) {
    r.def = std::string(k.default_value);
  } else if (!k.default_note.empty()) {
    r.def = std::string(k.default_note);
  } else {
    r.def = k.type == KeyType::kSection ? "" : "none";
  }
  r.range = range_text(k, md);
  r.applies = applies_text(k);
  r.doc = std::string(k.doc);
  if (k.type == KeyType::kSection) r.unit = "";
  return r;
}

std::string md_cell(std::string s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    // Escape a bare `|` (enum lists are escaped already).
    if (s[i] == '|' && (i == 0 || s[i - 1] != '\\')) out += '\\';
    out += s[i];
  }
  return out;
}

std::string_view top_section(std::string_view path) {
  const std::size_t end = path.find_first_of(".[");
  return end == std::string_view::npos ? std::string_view() : path.substr(0, end);
}

}  // namespace

std::string keys_table(std::string_view format) {
  const bool md = format == "md";
  std::vector<Row> rows;
  for (const KeyInfo& k : kKeys) rows.push_back(row(k, md));
  std::string out;
  if (md) {
    // One table for the top-level keys, then one per top-level section.
    std::vector<std::string_view> sections = {std::string_view()};
    for (const KeyInfo& k : kKeys) {
      const std::string_view s = top_section(k.path);
      if (!s.empty() && std::find(sections.begin(), sections.end(), s) == sections.end())
        sections.push_back(s);
    }
    for (std::string_view s : sections) {
      out += s.empty() ? "### Top level\n\n" : fmt::format("### `{}`\n\n", s);
      out += "| key | type | unit | default | range | applies | doc |\n";
      out += "|---|---|---|---|---|---|---|\n";
      for (std::size_t i = 0; i < rows.size(); ++i) {
        if (top_section(kKeys[i].path) != s) continue;
        const Row& r = rows[i];
        out += fmt::format("| {} | {} | {} | {} | {} | {} | {} |\n", r.path, md_cell(r.type),
                           md_cell(r.unit), md_cell(r.def), md_cell(r.range), md_cell(r.applies),
                           md_cell(r.doc));
      }
      out += "\n";
    }
    out.pop_back();  // one newline at the end
    return out;
  }
  std::size_t w_path = 3, w_type = 4, w_unit = 4, w_def = 7, w_range = 5;
  auto width = [](const std::string& s) {
    // Display width: count UTF-8 code points (every character here is one column wide).
    std::size_t n = 0;
    for (unsigned char c : s) n += (c & 0xC0) != 0x80;
    return n;
  };
  for (const Row& r : rows) {
    w_path = std::max(w_path, width(r.path));
    w_type = std::max(w_type, width(r.type));
    w_unit = std::max(w_unit, width(r.unit));
    w_def = std::min<std::size_t>(std::max(w_def, width(r.def)), 32);
    w_range = std::min<std::size_t>(std::max(w_range, width(r.range)), 32);
  }
  auto pad = [&](const std::string& s, std::size_t w) {
    const std::size_t n = width(s);
    return n >= w ? s + " " : s + std::string(w - n + 1, ' ');
  };
  auto line = [&](const Row& r) {
    std::string l = pad(r.path, w_path) + pad(r.type, w_type) + pad(r.unit, w_unit) +
                    pad(r.def, w_def) + pad(r.range, w_range) + r.doc;
    if (!r.applies.empty()) l += " [" + r.applies + "]";
    while (!l.empty() && l.back() == ' ') l.pop_back();
    return l + "\n";
  };
  out += line({"key", "type", "unit", "default", "range", "", "doc [applies]"});
  for (const Row& r : rows) out += line(r);
  return out;
}

}  // namespace quadtwist
