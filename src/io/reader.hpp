// quadtwist — internal: typed reading of scenario YAML with the key path in every error
// (SPEC §9). Shared by the scenario sections (scenario_io.cpp, scenario_layers.cpp); not
// installed, not part of the public API.
#pragma once

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <initializer_list>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "quadtwist/io/scenario_io.hpp"

namespace quadtwist::detail {

using Keys = std::initializer_list<std::string_view>;

inline std::string join(Keys keys) {
  std::string out;
  for (std::string_view k : keys) {
    if (!out.empty()) out += ", ";
    out += k;
  }
  return out;
}

inline bool valid_utf8(const std::string& s) {
  std::size_t i = 0;
  while (i < s.size()) {
    const auto c = static_cast<unsigned char>(s[i]);
    int len = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xE ? 3 : (c >> 3) == 0x1E ? 4 : 0;
    if (len == 0 || i + static_cast<std::size_t>(len) > s.size()) return false;
    for (int k = 1; k < len; ++k) {
      if ((static_cast<unsigned char>(s[i + static_cast<std::size_t>(k)]) >> 6) != 0x2)
        return false;
    }
    i += static_cast<std::size_t>(len);
  }
  return true;
}

/// A scalar as it may appear in a one-line message: control bytes escaped, at most 60 chars.
inline std::string printable(const std::string& s) {
  std::string out;
  for (char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    if (c < 0x20 || c == 0x7f) {
      out += fmt::format("\\x{:02x}", c);
    } else {
      out += ch;
    }
    if (out.size() > 60) return out + "…";
  }
  return out;
}

inline std::string describe_node(const YAML::Node& n) {
  if (n.IsNull()) return "null";
  if (n.IsScalar()) return fmt::format("'{}'", printable(n.Scalar()));
  if (n.IsSequence()) return fmt::format("a list of {}", n.size());
  if (n.IsMap()) return "a map";
  return "nothing";
}

/// Reads typed values out of YAML with the key path for error messages. `overrides` are the
/// dotted keys given with --set, so an error on one of them names --set as its source.
class Reader {
 public:
  Reader(std::string file, std::vector<std::pair<std::string, std::string>> overrides)
      : file_(std::move(file)), overrides_(std::move(overrides)) {}

  [[noreturn]] void fail(const std::string& key, const std::string& reason) const {
    fail_related(key, {key}, reason);
  }

  /// A failure on `key` whose value depends on the `related` keys too (e.g. the sample count
  /// on duration and sample_time): a --set on any of them is named as the source.
  [[noreturn]] void fail_related(const std::string& key, std::initializer_list<std::string> related,
                                 const std::string& reason) const {
    for (const auto& [k, text] : overrides_) {
      for (const std::string& rel : related) {
        if (rel == k || rel.starts_with(k + ".") || rel.starts_with(k + "[") ||
            k.starts_with(rel + ".")) {
          throw InputError(
              fmt::format("{} ({})", file_, text.starts_with("--") ? text : "--set " + text), key,
              reason);
        }
      }
    }
    throw InputError(file_, key, reason);
  }

  void require_map(const YAML::Node& n, const std::string& key) const {
    if (!n.IsMap()) fail(key, fmt::format("expected a map, got {}", describe_node(n)));
  }

  /// Every key of map `n` must be in `allowed`.
  void check_keys(const YAML::Node& n, const std::string& path, Keys allowed,
                  const std::string& what = "") const {
    require_map(n, path.empty() ? "<root>" : path);
    for (const auto& kv : n) {
      const std::string key = kv.first.Scalar();
      bool ok = false;
      for (std::string_view a : allowed) ok = ok || key == a;
      if (!ok) {
        fail(sub(path, key), fmt::format("unknown key{} (allowed: {})", what, join(allowed)));
      }
    }
  }

  static std::string sub(const std::string& path, std::string_view key) {
    return path.empty() ? std::string(key) : fmt::format("{}.{}", path, key);
  }

  double number(const YAML::Node& n, const std::string& key) const {
    if (!n.IsScalar()) fail(key, fmt::format("expected a number, got {}", describe_node(n)));
    double v = 0.0;
    try {
      v = n.as<double>();
    } catch (const YAML::Exception&) {
      fail(key, fmt::format("expected a number, got {}", describe_node(n)));
    }
    if (!std::isfinite(v)) fail(key, fmt::format("must be finite, got {}", printable(n.Scalar())));
    return v;
  }

  std::int64_t positive_int(const YAML::Node& n, const std::string& key) const {
    if (!n.IsScalar()) {
      fail(key, fmt::format("expected a positive integer, got {}", describe_node(n)));
    }
    long long v = 0;
    try {
      v = n.as<long long>();
    } catch (const YAML::Exception&) {
      fail(key, fmt::format("must be a positive integer, got {}", describe_node(n)));
    }
    if (v < 1) fail(key, fmt::format("must be a positive integer, got {}", v));
    return v;
  }

  std::string string(const YAML::Node& n, const std::string& key) const {
    if (!n.IsScalar()) fail(key, fmt::format("expected a string, got {}", describe_node(n)));
    if (!valid_utf8(n.Scalar())) fail(key, "is not valid UTF-8");
    return n.Scalar();
  }

  template <int N>
  Eigen::Matrix<double, N, 1> vec(const YAML::Node& n, const std::string& key, bool scalar_ok,
                                  std::string_view names) const {
    Eigen::Matrix<double, N, 1> v;
    if (n.IsScalar() && scalar_ok) {
      v.setConstant(number(n, key));
      return v;
    }
    if (!n.IsSequence() || static_cast<int>(n.size()) != N) {
      fail(key, fmt::format("expected {}{} numbers ({}), got {}", scalar_ok ? "a number or " : "",
                            N, names, describe_node(n)));
    }
    for (int i = 0; i < N; ++i) {
      v[i] = number(n[static_cast<std::size_t>(i)], fmt::format("{}[{}]", key, i));
    }
    return v;
  }

  Vec6 axes(const YAML::Node& n, const std::string& key) const {
    return vec<6>(n, key, true, "x, y, z, phi, theta, psi");
  }

 private:
  std::string file_;
  std::vector<std::pair<std::string, std::string>> overrides_;
};

// Range checks --------------------------------------------------------------------------

inline void positive(const Reader& r, const std::string& key, double v) {
  if (!(v > 0.0)) r.fail(key, fmt::format("must be positive, got {}", v));
}
inline void non_negative(const Reader& r, const std::string& key, double v) {
  if (v < 0.0) r.fail(key, fmt::format("must be non-negative, got {}", v));
}
template <int N>
void positive(const Reader& r, const std::string& key, const Eigen::Matrix<double, N, 1>& v) {
  for (int i = 0; i < N; ++i) {
    if (!(v[i] > 0.0))
      r.fail(fmt::format("{}[{}]", key, i), fmt::format("must be positive, got {}", v[i]));
  }
}
inline void non_negative(const Reader& r, const std::string& key, const Vec6& v) {
  for (int i = 0; i < 6; ++i) {
    if (v[i] < 0.0) {
      r.fail(fmt::format("{}[{}]", key, i),
             fmt::format("must be non-negative ({} axis), got {}", kAxisNames[i], v[i]));
    }
  }
}

}  // namespace quadtwist::detail
