// quadtwist — internal to src/tune: what the tuning file's reader (tune.cpp) shares with the
// reader of its parameters (read_parameters.cpp, docs/tuning.md#parameters). Not installed.
#pragma once

#include <yaml-cpp/yaml.h>

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "../detail/yaml_reader.hpp"
#include "quadtwist/tune/tune.hpp"

namespace quadtwist::tune {

/// Controller type and adaptation of a contender over the base (`astsmc:barrier` →
/// astsmc, barrier; a label: what its lines resolve to).
[[nodiscard]] std::pair<std::string, std::string> controller_law(const Tuning& t,
                                                                 const std::string& name);

/// What a contender's parameters are read against: the file's reader, the tuning read so far,
/// and the leaves of the base scenario as that contender flies it.
struct Context {
  const detail::Reader& r;
  const Tuning& t;
  std::map<std::string, YAML::Node> leaves;
};

/// The parameters of section `n` (`tune.parameters` or `tune.parameters_for.NAME`, named by
/// `prefix`) for `controller`: each path resolved, its bounds read and checked.
[[nodiscard]] std::vector<Parameter> read_parameters(const Context& cx, const YAML::Node& n,
                                                     const std::string& prefix,
                                                     const std::string& controller);
/// The built-in parameters of `controller` (default_parameters), resolved and checked.
[[nodiscard]] std::vector<Parameter> builtin_parameters(const Context& cx,
                                                        const std::string& controller);
/// Resolves a parameter's path (`key`, `key[i]`, `key[a:b]`) against the leaves of the base
/// (a numeric scenario key; fails naming `errkey`); the bounds are left for the caller.
[[nodiscard]] Parameter resolve_parameter(const detail::Reader& r, const std::string& path,
                                          const std::string& errkey,
                                          const std::map<std::string, YAML::Node>& leaves);
/// Fails when two parameters tune the same element, or a flight set's `vary` draws one.
void check_overlaps(const detail::Reader& r, const std::vector<Parameter>& ps,
                    const std::string& prefix, const std::vector<const FlightSet*>& sets);

}  // namespace quadtwist::tune
