// quadtwist — internal: the numeric keys that campaign `vary` (docs/campaigns.md) and `tune`
// parameters (docs/tuning.md) address by dotted path. The schema (quadtwist/io/schema.hpp) says
// which paths are keys and which are numeric; the resolved base scenario gives each key's
// base value. Internal (src/detail/, shared by campaign/ and tune/): not installed, not part of
// the public API.
#pragma once

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>

#include "quadtwist/io/schema.hpp"
#include "yaml_reader.hpp"

namespace quadtwist::detail {

/// Leaves of a resolved scenario: path → node (scalars, null, or lists of scalars). The
/// elements of a list of maps are addressed by index: `faults[0].scale`, `wind.gusts[1].rise`.
inline void flatten(const YAML::Node& n, const std::string& path,
                    std::map<std::string, YAML::Node>& out) {
  if (n.IsMap()) {
    for (const auto& kv : n) {
      const std::string key = kv.first.Scalar();
      flatten(kv.second, path.empty() ? key : path + "." + key, out);
    }
    return;
  }
  if (n.IsSequence()) {
    // A list of vectors (wind.profile.values): each element is a leaf, `path[i]`.
    bool vectors = n.size() > 0;
    for (const auto& e : n) vectors = vectors && e.IsSequence();
    if (vectors) {
      for (std::size_t i = 0; i < n.size(); ++i) out[fmt::format("{}[{}]", path, i)] = n[i];
      return;
    }
    bool maps = n.size() > 0;
    for (const auto& e : n) {
      if (!e.IsScalar()) {
        if (!e.IsMap()) return;
      } else {
        maps = false;
      }
    }
    if (maps) {
      for (std::size_t i = 0; i < n.size(); ++i) flatten(n[i], fmt::format("{}[{}]", path, i), out);
      return;
    }
    for (const auto& e : n) {
      if (!e.IsScalar()) return;
    }
  }
  out[path] = n;
}

/// Where the element index of `path` starts (`vehicle.inertia[0]`, `controller.beta1[0:3]`),
/// or npos. Only a trailing `[…]` addresses a vector element; a list index inside the path
/// (`faults[0].effectiveness`) is part of the key. Campaign `vary` and `tune` parameters
/// split their paths here, so both reach list elements the same way as `--set`.
inline std::size_t element_bracket(const std::string& path) {
  if (path.empty() || path.back() != ']') return std::string::npos;
  return path.rfind('[');
}

/// A finite number in a scalar node.
inline bool numeric(const YAML::Node& n, double& v) {
  if (!n.IsScalar()) return false;
  try {
    v = n.as<double>();
    return std::isfinite(v);
  } catch (const YAML::Exception&) {
    return false;
  }
}

/// The base node of the numeric scenario key `path` (no element index), or a failure at
/// `errkey`: not a key (with the nearest numeric key), not numeric (an enum names its
/// words), or a key of another reference or yaw type than the base scenario's.
inline const YAML::Node& numeric_leaf(const Reader& r, const std::string& path,
                                      const std::string& errkey,
                                      const std::map<std::string, YAML::Node>& leaves) {
  const KeyInfo* info = find_key(path);
  if (info == nullptr || path.find("[i]") != std::string::npos) {
    const std::string near = nearest_key(path, is_numeric_key);
    r.fail(errkey,
           fmt::format("'{}' is not a numeric scenario key{}", path,
                       near.empty() ? std::string() : fmt::format(" (did you mean '{}'?)", near)));
  }
  if (!is_numeric_key(*info)) {
    r.fail(errkey,
           fmt::format("'{}' is not numeric (it is {})", path,
                       info->type == KeyType::kEnum ? fmt::format("one of {}", info->allowed)
                                                    : fmt::format("a {}", to_string(info->type))));
  }
  const auto it = leaves.find(path);
  if (const std::size_t close = path.rfind(']'); it == leaves.end() && close != std::string::npos) {
    // An element of a list of maps: it may be missing, or of another type.
    const std::string element = path.substr(0, close + 1);
    const std::string list = element.substr(0, element.rfind('['));
    std::size_t count = 0;
    bool exists = false;
    for (const auto& [k, v] : leaves) {
      exists = exists || k.starts_with(element + ".");
      if (k.starts_with(list + "[")) {
        const std::size_t e = k.find(']', list.size());
        count = std::max<std::size_t>(count, std::stoul(k.substr(list.size() + 1, e)) + 1);
      }
    }
    if (!exists) {
      r.fail(errkey, fmt::format("no element {}: the base scenario's '{}' has {} element{}",
                                 element, list, count, count == 1 ? "" : "s"));
    }
  }
  if (it == leaves.end()) {
    r.fail(errkey, fmt::format("'{}' does not apply to the base scenario (only with {}: {})", path,
                               info->when, info->when_values));
  }
  return it->second;
}

}  // namespace quadtwist::detail
