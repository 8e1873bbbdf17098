// quadtwist — contenders and base overrides of campaign and tuning files (contenders.hpp).
#include "contenders.hpp"

#include <fmt/format.h>

#include "quadtwist/io/scenario_io.hpp"
#include "quadtwist/study/controller_name.hpp"

namespace quadtwist::campaign {
namespace {

/// A value as --set text: a scalar as written, anything else as one line of YAML flow.
std::string flow_text(const YAML::Node& v) {
  if (v.IsScalar()) return v.Scalar();
  if (v.IsNull()) return "null";
  YAML::Emitter em;
  em << YAML::Flow << v;
  return em.c_str();
}

/// The scenario key named by a line `KEY=VALUE`.
std::string line_key(const std::string& line) { return line.substr(0, line.find('=')); }

/// Parses the base with `lines`; on failure names `prefix` + the failing scenario key.
void check_lines(const detail::Reader& r, const std::vector<std::string>& base_sets,
                 const std::vector<std::string>& lines, const std::string& prefix,
                 const std::string& base_text, const std::string& base_source) {
  std::vector<std::string> sets = base_sets;
  sets.insert(sets.end(), lines.begin(), lines.end());
  try {
    (void)parse_scenario(base_text, base_source, sets);
  } catch (const InputError& e) {
    // Name the line that failed (the scenario key of the error, or the first line whose key
    // the error's key starts with).
    std::string at = e.key();
    for (const std::string& l : lines) {
      const std::string k = line_key(l);
      if (at.empty() || at == k || at.starts_with(k + ".") || at.starts_with(k + "[")) {
        if (at.empty()) at = k;
        break;
      }
    }
    r.fail(prefix + "." + at, e.reason());
  }
}

}  // namespace

std::vector<std::string> override_lines(const detail::Reader& r, const YAML::Node& n,
                                        const std::string& key, bool controller_only) {
  std::vector<std::string> out;
  if (!n || n.IsNull()) return out;
  r.require_map(n, key);
  for (const auto& kv : n) {
    const std::string k = kv.first.Scalar();
    if (k.empty()) r.fail(key, "an empty key");
    if (controller_only && !k.starts_with("controller.")) {
      r.fail(key + "." + k,
             "only controller keys (controller.*) may be set per contender; the world is the "
             "base scenario's");
    }
    if (k.find('=') != std::string::npos) r.fail(key + "." + k, "a key has no '='");
    out.push_back(k + "=" + flow_text(kv.second));
  }
  return out;
}

Contender read_contender(const detail::Reader& r, const YAML::Node& n, const std::string& key,
                         const std::string& base_text, const std::string& base_source,
                         const std::vector<std::string>& base_sets) {
  Contender c;
  if (!n.IsMap()) {
    c.name = r.string(n, key);
    std::string reason;
    if (!study::parse_controller_name(c.name, reason)) r.fail(key, reason);
    return c;
  }
  r.check_keys(n, key, {"name", "set"});
  if (!n["name"]) r.fail(key + ".name", "missing (the contender's label)");
  c.name = r.string(n["name"], key + ".name");
  c.labelled = true;
  if (c.name.find_first_not_of(" \t") == std::string::npos) {
    r.fail(key + ".name", "a label must not be empty");
  }
  std::string reason;
  if (const auto law = study::parse_controller_name(c.name, reason)) c.sets = law->overrides();
  const std::vector<std::string> lines = override_lines(r, n["set"], key + ".set", true);
  check_lines(r, base_sets, lines, key + ".set", base_text, base_source);
  c.sets.insert(c.sets.end(), lines.begin(), lines.end());
  return c;
}

void check_contenders(const detail::Reader& r, const std::vector<Contender>& cs,
                      const std::vector<std::string>& keys) {
  for (std::size_t i = 0; i < cs.size(); ++i) {
    const std::string file = study::ControllerName::controller_file_name(cs[i].name);
    for (std::size_t j = 0; j < i; ++j) {
      if (cs[j].name == cs[i].name)
        r.fail(keys[i], fmt::format("'{}' is listed twice", cs[i].name));
      if (study::ControllerName::controller_file_name(cs[j].name) == file) {
        r.fail(keys[i], fmt::format("'{}' and '{}' give the same file name '{}' (every "
                                    "character outside [A-Za-z0-9_-] becomes '_')",
                                    cs[j].name, cs[i].name, file));
      }
    }
  }
}

void check_base_sets(const detail::Reader& r, const std::vector<std::string>& lines,
                     const std::string& key, const std::string& base_text,
                     const std::string& base_source) {
  check_lines(r, {}, lines, key, base_text, base_source);
}

}  // namespace quadtwist::campaign
