// quadtwist — internal to src/campaign: the key resolution that campaign `vary` and `sweep`
// share (docs/campaigns.md#envelopes), and the sweep parser. Not installed.
#pragma once

#include <yaml-cpp/yaml.h>

#include <map>
#include <string>

#include "../detail/yaml_reader.hpp"
#include "quadtwist/campaign/campaign.hpp"

namespace quadtwist::campaign {

/// A numeric scenario key by dotted path (`vehicle.mass`, `vehicle.inertia[2]`,
/// `faults[0].effectiveness`) with its base value(s) from the resolved base `leaves`; a
/// failure names `key`.
[[nodiscard]] VaryKey resolve_key(const detail::Reader& r, const std::string& path,
                                  const std::string& key,
                                  const std::map<std::string, YAML::Node>& leaves);

/// Reads `campaign.sweep` into c.sweeps (c.vary already read: a swept key may not be varied).
void parse_sweeps(const detail::Reader& r, const YAML::Node& n,
                  const std::map<std::string, YAML::Node>& leaves, Campaign& c);

}  // namespace quadtwist::campaign
