// quadtwist — internal: the base scenario of a campaign, tuning or falsification file
// (docs/campaigns.md#the-campaign-file): a preset name, or a scenario file (a relative path is
// also looked up beside the file that names it). Not installed.
#pragma once

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "quadtwist/io/presets.hpp"
#include "quadtwist/io/scenario_io.hpp"
#include "yaml_reader.hpp"

namespace quadtwist::detail {

struct BaseFile {
  std::string base;    ///< the preset name, or the scenario file's path as found
  std::string text;    ///< its YAML text
  std::string source;  ///< as error messages name it: `preset NAME` or the path
};

/// Reads the base `base` named at `key` of the file `source`; fails naming `key` when it is
/// neither a preset nor a readable file.
inline BaseFile read_base_file(const Reader& r, const std::string& base, const std::string& source,
                               const std::string& key) {
  namespace fs = std::filesystem;
  BaseFile b;
  if (auto p = find_preset(base)) {
    b.base = base;
    b.text = std::string(p->yaml);
    b.source = fmt::format("preset {}", base);
    return b;
  }
  fs::path bp(base);
  const fs::path beside = fs::path(source).parent_path() / bp;
  std::error_code ec;
  if (bp.is_relative() && !fs::exists(bp, ec) && fs::exists(beside, ec)) bp = beside;
  if (!fs::is_regular_file(bp, ec)) {
    r.fail(key, fmt::format("'{}' is neither a preset nor a scenario file", base));
  }
  std::ifstream in(bp, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  b.base = bp.string();
  b.text = ss.str();
  b.source = bp.string();
  return b;
}

/// An optimizer's or a flight set's seed at `key`: digits only, at most 2^64 − 1 (the rule of
/// a scenario's `seed`, docs/realistic-world.md#random-numbers).
inline std::uint64_t read_seed(const Reader& r, const YAML::Node& v, const std::string& key) {
  const std::string s = v.IsScalar() ? v.Scalar() : std::string();
  if (s.empty() || s.find_first_not_of("0123456789") != std::string::npos || s.size() > 20) {
    r.fail(key, fmt::format("must be a non-negative integer, got {}", describe_node(v)));
  }
  try {
    return std::stoull(s);
  } catch (const std::exception&) {
    r.fail(key, fmt::format("must be at most 2^64 - 1, got {}", s));
  }
}

/// The base's text with the requirements of a campaign, tuning or falsification file (the map
/// at `key`, NAME: formula) added; a name in both is the file's. The formulas are checked when
/// the base is read.
inline std::string with_requirements(const Reader& r, const std::string& base_text,
                                     const YAML::Node& reqs, const std::string& key) {
  if (!reqs || reqs.IsNull()) return base_text;
  r.require_map(reqs, key);
  YAML::Node root = YAML::Load(base_text);
  if (!root.IsMap()) return base_text;  // the base's own validation reports it
  if (!root["requirements"] || root["requirements"].IsNull()) {
    root["requirements"] = YAML::Node(YAML::NodeType::Map);
  }
  YAML::Node q = root["requirements"];
  for (const auto& kv : reqs) {
    const std::string name = kv.first.Scalar();
    if (!kv.second.IsScalar()) {
      r.fail(key + "." + name,
             fmt::format("expected a formula (a string), got {}", describe_node(kv.second)));
    }
    q[name] = kv.second.Scalar();
  }
  YAML::Emitter em;
  em << root;
  return em.c_str();
}

/// Parses the base (with the file's requirements added, with_requirements) under `sets`; a
/// fault in a requirement of the file is named as the file's key: `PREFIX.requirements.NAME`
/// of `source`, with its caret.
inline Scenario parse_base_with_requirements(const std::string& base_text,
                                             const std::string& base_source,
                                             const std::vector<std::string>& sets,
                                             const YAML::Node& reqs, const std::string& source,
                                             const std::string& prefix) {
  try {
    return parse_scenario(base_text, base_source, sets);
  } catch (const InputError& e) {
    if (e.key().starts_with("requirements.") && reqs && reqs.IsMap() && reqs[e.key().substr(13)]) {
      throw InputError(source, prefix + "." + e.key(), e.reason());
    }
    throw;
  }
}

}  // namespace quadtwist::detail
