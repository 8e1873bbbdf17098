// quadtwist — internal: the realistic-world sections of a scenario file
// (docs/realistic-world.md#wind wind, docs/realistic-world.md#rotors-and-motors actuators,
// docs/realistic-world.md#sensors sensors, docs/realistic-world.md#random-numbers seed): reading,
// cross-key validation and printing.
#pragma once

#include <string>

#include "../detail/yaml_reader.hpp"
#include "scenario_tree.hpp"

namespace quadtwist::detail {

void read_seed(const Reader& r, const YAML::Node& n, Scenario& sc);
void read_wind(const Reader& r, const YAML::Node& n, Scenario& sc);
void read_actuators(const Reader& r, const YAML::Node& n, Scenario& sc);
void read_sensors(const Reader& r, const YAML::Node& n, Scenario& sc);
/// Checks that need several sections (rotors need coupling: attitude; sensor rates and
/// delays against sample_time). Called after every section is read.
void validate_layers(const Reader& r, const Scenario& sc);
/// `seed`, `wind`, `actuators` and `sensors` appended to the resolved scenario's tree
/// (scenario_tree.hpp; every key, re-runnable).
void add_layers(YNode& root, const Scenario& sc);

}  // namespace quadtwist::detail
