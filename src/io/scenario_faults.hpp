// quadtwist — internal: the `faults` list of a scenario file (docs/realistic-world.md#faults):
// reading with the key path in every error, and printing. Not installed.
#pragma once

#include <string>

#include "../detail/yaml_reader.hpp"
#include "scenario_tree.hpp"

namespace quadtwist::detail {

/// Reads `faults` (a list of maps, or null/[] for none) into sc.faults. Needs sc.actuators
/// already read: rotor and thrust_limit faults need `actuators.model: rotors`.
void read_faults(const Reader& r, const YAML::Node& n, Scenario& sc);
/// `faults` appended to the resolved scenario's tree (scenario_tree.hpp; every field,
/// re-runnable).
void add_faults(YNode& root, const Scenario& sc);

}  // namespace quadtwist::detail
