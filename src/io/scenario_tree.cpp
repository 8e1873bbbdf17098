// quadtwist — internal: the resolved scenario's tree, as YAML text and as JSON
// (scenario_tree.hpp).
#include "scenario_tree.hpp"

#include <fmt/format.h>

#include <cctype>
#include <cerrno>
#include <cstdlib>

namespace quadtwist::detail {

using json = nlohmann::json;

YNode& YNode::add(std::string key, YNode value) {
  entries.push_back(YEntry{std::move(key), std::move(value)});
  return entries.back().value;
}

YNode plain(std::string text) {
  YNode n;
  n.text = std::move(text);
  return n;
}

YNode number(double v) { return plain(fmt::format("{}", v)); }

YNode quoted(std::string text) {
  YNode n = plain(std::move(text));
  n.kind = YNode::Kind::kQuoted;
  return n;
}

YNode map(bool flow) {
  YNode n;
  n.kind = YNode::Kind::kMap;
  n.flow = flow;
  return n;
}

YNode list(bool flow) {
  YNode n;
  n.kind = YNode::Kind::kList;
  n.flow = flow;
  return n;
}

namespace {

std::string quote(const std::string& s) {
  std::string out = "\"";
  for (char ch : s) {
    if (ch == '"' || ch == '\\') out += '\\';
    if (ch == '\n') {
      out += "\\n";
      continue;
    }
    out += ch;
  }
  return out + "\"";
}

/// A node on one line: a scalar, or a map or list in flow style.
std::string inline_text(const YNode& n) {
  switch (n.kind) {
    case YNode::Kind::kPlain:
      return n.text;
    case YNode::Kind::kQuoted:
      return quote(n.text);
    case YNode::Kind::kMap: {
      std::string s = "{";
      for (std::size_t i = 0; i < n.entries.size(); ++i) {
        s += (i ? ", " : "") + n.entries[i].key + ": " + inline_text(n.entries[i].value);
      }
      return s + "}";
    }
    case YNode::Kind::kList: {
      std::string s = "[";
      for (std::size_t i = 0; i < n.items.size(); ++i)
        s += (i ? ", " : "") + inline_text(n.items[i]);
      return s + "]";
    }
  }
  return {};
}

void render_entries(std::string& out, const YNode& m, std::size_t indent) {
  const std::string pad(indent, ' ');
  for (const auto& [key, v] : m.entries) {
    if (!v.note.empty()) out += pad + "# " + v.note + "\n";
    const std::string comment = v.comment.empty() ? std::string() : "  # " + v.comment;
    const bool block_map = v.kind == YNode::Kind::kMap && !v.flow;
    const bool block_list = v.kind == YNode::Kind::kList && !v.flow && !v.items.empty();
    if (block_map) {
      out += pad + key + ":" + comment + "\n";
      render_entries(out, v, indent + 2);
    } else if (block_list) {
      out += pad + key + ":" + comment + "\n";
      for (const YNode& item : v.items) out += pad + "  - " + inline_text(item) + "\n";
    } else {
      out += pad + key + ": " + inline_text(v) + comment + "\n";
    }
  }
}

/// False when strtoll, strtoull and strtod would all find no number at the start of s: after
/// blanks and a sign, none of them starts but on a digit, a '.' (".5", and the hexadecimal
/// "0x"), or "inf" / "nan" in any case. Most words skip the three reads.
bool may_be_number(const std::string& s) {
  std::size_t i = 0;
  while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i])) != 0) ++i;
  if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
  if (i == s.size()) return false;
  const char c = s[i];
  return (c >= '0' && c <= '9') || c == '.' || c == 'i' || c == 'I' || c == 'n' || c == 'N';
}

/// What std::stoll, std::stoull and std::stod accept with pos == s.size(), without their
/// exceptions (a word such as `none` or `integral` made all three throw): strto* reading the
/// whole text with no range error.
template <class T, class Read>
bool read_whole(const std::string& s, T& out, Read read) {
  char* stop = nullptr;
  errno = 0;
  out = read(s.c_str(), &stop);
  return stop == s.c_str() + s.size() && errno != ERANGE;
}

}  // namespace

std::string render_yaml(const YNode& root) {
  std::string out;
  render_entries(out, root, 0);
  return out;
}

json plain_scalar_json(const std::string& s) {
  // YAML's null words (the core schema); the printer writes `null` only.
  if (s.empty() || s == "~" || s == "null" || s == "Null" || s == "NULL") return nullptr;
  if (may_be_number(s)) {
    const int saved = errno;
    json out;
    long long i = 0;
    unsigned long long u = 0;
    double d = 0.0;
    if (read_whole(s, i, [](const char* b, char** e) { return std::strtoll(b, e, 10); })) {
      out = i;
    } else if (s[0] != '-' &&  // a seed up to 2^64 − 1 stays an exact unsigned integer
               read_whole(s, u, [](const char* b, char** e) { return std::strtoull(b, e, 10); })) {
      out = u;
    } else if (read_whole(s, d, [](const char* b, char** e) { return std::strtod(b, e); })) {
      out = d;
    }
    errno = saved;
    if (!out.is_null()) return out;
  }
  return s;
}

json to_json(const YNode& n) {
  switch (n.kind) {
    case YNode::Kind::kPlain:
      return plain_scalar_json(n.text);
    case YNode::Kind::kQuoted:
      return n.text;
    case YNode::Kind::kMap: {
      json j = json::object();
      for (const auto& [key, v] : n.entries) j[key] = to_json(v);
      return j;
    }
    case YNode::Kind::kList: {
      json j = json::array();
      for (const YNode& v : n.items) j.push_back(to_json(v));
      return j;
    }
  }
  return nullptr;
}

}  // namespace quadtwist::detail
