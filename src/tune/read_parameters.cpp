// quadtwist — the parameters of a tuning file (docs/tuning.md#parameters): a parameter's path
// (`key`, `key[i]`, `key[a:b]`) against the base scenario's keys, its bounds and log scale,
// the checks of each bound against the scenario's own validation and of overlaps with other
// parameters and the flight sets' draws, and the built-in parameters. The rest of the file is
// read in tune.cpp.
#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <limits>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "../detail/base_leaves.hpp"
#include "../detail/yaml_reader.hpp"
#include "internal.hpp"
#include "quadtwist/tune/tune.hpp"

namespace quadtwist::tune {

using detail::describe_node;
using detail::numeric;
using detail::Reader;

namespace {

/// Parses `key`, `key[i]` or `key[a:b]` against the leaves; fills key, begin, end, base.
Parameter resolve_path(const Reader& r, const std::string& path, const std::string& errkey,
                       const std::map<std::string, YAML::Node>& leaves) {
  Parameter p;
  p.path = path;
  p.key = path;
  bool indexed = false;
  if (const auto br = detail::element_bracket(path); br != std::string::npos) {
    indexed = true;
    p.key = path.substr(0, br);
    const std::string idx = path.substr(br + 1);
    auto small_int = [](const std::string& s, int& v) {
      if (s.empty() || s.size() > 3 || s.find_first_not_of("0123456789") != std::string::npos)
        return false;
      v = std::stoi(s);
      return true;
    };
    bool good = !idx.empty() && idx.back() == ']';
    const std::string inner = good ? idx.substr(0, idx.size() - 1) : std::string();
    if (good) {
      if (const auto colon = inner.find(':'); colon != std::string::npos) {
        good =
            small_int(inner.substr(0, colon), p.begin) && small_int(inner.substr(colon + 1), p.end);
      } else {
        good = small_int(inner, p.begin);
        p.end = p.begin + 1;
      }
    }
    if (!good) {
      r.fail(errkey,
             "an element is addressed as KEY[i] and a slice as KEY[a:b] (end exclusive), with "
             "small non-negative integers");
    }
  }
  if (p.key == "seed") r.fail(errkey, "the scenario seed is not a tunable parameter");
  // docs/tuning.md: a numeric scenario key of the schema, as campaign `vary` addresses it.
  const YAML::Node leaf = detail::numeric_leaf(r, p.key, errkey, leaves);
  double x = 0.0;
  if (leaf.IsSequence()) {
    p.is_vector = true;
    for (std::size_t i = 0; i < leaf.size(); ++i) {
      if (!numeric(leaf[i], x)) r.fail(errkey, fmt::format("'{}' is not numeric", p.key));
      p.full_base.push_back(x);
    }
    const int n = static_cast<int>(p.full_base.size());
    if (!indexed) {
      r.fail(errkey, fmt::format("'{}' is a vector of {}: tune one element ('{}[0]') or a slice "
                                 "sharing one value ('{}[0:{}]')",
                                 p.key, n, p.key, p.key, n));
    }
    if (p.begin >= p.end) {
      r.fail(errkey, fmt::format("empty slice [{}:{}] (the end is exclusive)", p.begin, p.end));
    }
    if (p.end > n) {
      r.fail(errkey,
             fmt::format("{} is out of range: '{}' has {} elements (0 … {})",
                         p.end - p.begin == 1 ? fmt::format("element {}", p.begin)
                                              : fmt::format("slice [{}:{}]", p.begin, p.end),
                         p.key, n, n - 1));
    }
    p.base = p.full_base[static_cast<std::size_t>(p.begin)];
  } else {
    if (indexed) r.fail(errkey, fmt::format("'{}' is not a vector", p.key));
    if (leaf.IsNull()) {
      p.base = std::numeric_limits<double>::quiet_NaN();
    } else if (numeric(leaf, x)) {
      p.base = x;
    } else {
      r.fail(errkey, fmt::format("'{}' is not numeric (it is {})", p.key, describe_node(leaf)));
    }
  }
  return p;
}

/// Reads `path: [lo, hi]` or `path: {bounds: [lo, hi], log: true}`.
void read_bounds(const Reader& r, const YAML::Node& v, const std::string& key, Parameter& p) {
  // reset(), not operator=: assigning a yaml-cpp node that shares v's data would rewrite v.
  YAML::Node b;
  b.reset(v);
  if (v.IsMap()) {
    r.check_keys(v, key, {"bounds", "log"});
    if (!v["bounds"]) r.fail(key + ".bounds", "missing (the range [lower, upper])");
    b.reset(v["bounds"]);
    if (auto l = v["log"]) {
      if (!l.IsScalar() || (l.Scalar() != "true" && l.Scalar() != "false")) {
        r.fail(key + ".log", fmt::format("expected true or false, got {}", describe_node(l)));
      }
      p.log = l.Scalar() == "true";
    }
  }
  const std::string bkey = v.IsMap() ? key + ".bounds" : key;
  if (!b.IsSequence() || b.size() != 2) {
    r.fail(bkey, fmt::format("expected the bounds [lower, upper] (or {{bounds: [lower, upper], "
                             "log: true}}), got {}",
                             describe_node(b)));
  }
  p.lower = r.number(b[0], bkey + "[0]");
  p.upper = r.number(b[1], bkey + "[1]");
}

/// Checks a parameter's bounds: lower < upper, positive in log scale, and each bound passes
/// the scenario's own validation when substituted into the base (other parameters at base).
void check_parameter(const Context& cx, const Parameter& p, const std::string& key,
                     const std::string& controller) {
  const Reader& r = cx.r;
  if (!(p.lower < p.upper)) {
    r.fail(key, fmt::format("the lower bound must be less than the upper, got [{}, {}]", p.lower,
                            p.upper));
  }
  if (p.log && !(p.lower > 0.0)) {
    r.fail(key, fmt::format("log scale needs positive bounds, got lower bound {}", p.lower));
  }
  ControllerTuning one{controller, {p}, ""};
  for (const auto& [which, value] : {std::pair{"lower", p.lower}, std::pair{"upper", p.upper}}) {
    // The order of tuned_scenario: a label's lines, the value; or the value, the law name's.
    const bool labelled = cx.t.contender_sets.count(controller) > 0;
    std::vector<std::string> sets = cx.t.sets;
    if (labelled) {
      for (const std::string& s : contender_overrides(cx.t, controller)) sets.push_back(s);
    }
    for (const std::string& s : parameter_sets(cx.t, one, {value})) sets.push_back(s);
    if (!labelled) {
      for (const std::string& s : contender_overrides(cx.t, controller)) sets.push_back(s);
    }
    try {
      (void)parse_scenario(cx.t.base_text, cx.t.base_source, sets);
    } catch (const InputError& e) {
      r.fail(key, fmt::format("the {} bound {} is outside the valid range: {}: {}", which, value,
                              e.key(), e.reason()));
    }
  }
}

}  // namespace

Parameter resolve_parameter(const Reader& r, const std::string& path, const std::string& errkey,
                            const std::map<std::string, YAML::Node>& leaves) {
  return resolve_path(r, path, errkey, leaves);
}

void check_overlaps(const Reader& r, const std::vector<Parameter>& ps, const std::string& prefix,
                    const std::vector<const FlightSet*>& sets) {
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const Parameter& a = ps[i];
    const std::string key = prefix + "." + a.path;
    for (std::size_t j = 0; j < i; ++j) {
      const Parameter& b = ps[j];
      if (a.key == b.key && (!a.is_vector || (a.begin < b.end && b.begin < a.end))) {
        r.fail(key, fmt::format("overlaps '{}': each element is tuned at most once", b.path));
      }
    }
    for (const FlightSet* s : sets) {
      if (s->nominal) continue;
      for (const campaign::VaryKey& v : s->campaign.vary) {
        if (v.base_path != a.key) continue;
        if (v.element < 0 || !a.is_vector || (v.element >= a.begin && v.element < a.end)) {
          r.fail(key, fmt::format("'{}' is also drawn by the flight set's vary ('{}'): a tuned "
                                  "key cannot be drawn",
                                  a.path, v.path));
        }
      }
    }
  }
}

std::vector<Parameter> read_parameters(const Context& cx, const YAML::Node& n,
                                       const std::string& prefix, const std::string& controller) {
  const Reader& r = cx.r;
  r.require_map(n, prefix);
  if (n.size() == 0) r.fail(prefix, "no parameters (give at least one `KEY: [lower, upper]`)");
  std::vector<Parameter> out;
  for (const auto& kv : n) {
    const std::string path = kv.first.Scalar();
    const std::string key = prefix + "." + path;
    Parameter p = resolve_path(r, path, key, cx.leaves);
    read_bounds(r, kv.second, key, p);
    check_parameter(cx, p, key, controller);
    out.push_back(p);
  }
  return out;
}

std::vector<Parameter> builtin_parameters(const Context& cx, const std::string& controller) {
  std::vector<Parameter> out;
  const auto [type, adaptation] = controller_law(cx.t, controller);
  for (const auto& [path, b] : default_parameters(type, adaptation)) {
    const std::string key = fmt::format("built-in parameters of {}: {}", controller, path);
    Parameter p = resolve_path(cx.r, path, key, cx.leaves);
    p.lower = b.first;
    p.upper = b.second;
    p.log = true;
    check_parameter(cx, p, key, controller);
    out.push_back(p);
  }
  return out;
}

}  // namespace quadtwist::tune
