// quadtwist — controller names: `TYPE[:ADAPTATION][+freeze]` (study/controller_name.hpp).
#include "quadtwist/study/controller_name.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "quadtwist/io/scenario_io.hpp"
#include "quadtwist/io/schema.hpp"

namespace quadtwist::study {
namespace {

constexpr std::string_view kFreeze = "+freeze";

/// The ", "-separated words of an enum key of the schema.
std::vector<std::string> words(std::string_view path) {
  std::vector<std::string> out;
  const KeyInfo* k = find_key(path);
  if (k == nullptr) return out;
  std::string_view s = k->allowed;
  while (!s.empty()) {
    const auto comma = s.find(',');
    std::string_view w = s.substr(0, comma);
    while (!w.empty() && w.front() == ' ') w.remove_prefix(1);
    while (!w.empty() && w.back() == ' ') w.remove_suffix(1);
    if (!w.empty()) out.emplace_back(w);
    if (comma == std::string_view::npos) break;
    s.remove_prefix(comma + 1);
  }
  return out;
}

std::string did_you_mean(const std::string& word, const std::vector<std::string>& names) {
  const std::string near = nearest(word, names);
  return near.empty() ? std::string() : fmt::format(" (did you mean '{}'?)", near);
}

}  // namespace

std::string_view controller_types() {
  const KeyInfo* k = find_key("controller.type");
  return k != nullptr ? k->allowed : std::string_view("astsmc, stsmc, smc, pid");
}

std::vector<std::string> controller_type_list() { return words("controller.type"); }

std::vector<std::string> ControllerName::overrides() const {
  std::vector<std::string> sets{"controller.type=" + type};
  if (!adaptation.empty()) sets.push_back("controller.adaptation=" + adaptation);
  if (freeze) sets.emplace_back("controller.anti_windup=freeze");
  return sets;
}

std::string ControllerName::controller_file_name(std::string_view name) {
  std::string s(name);
  for (char& c : s) {
    const bool keep = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') ||
                      c == '_' || c == '-';
    if (!keep) c = '_';
  }
  return s;
}

std::optional<ControllerName> parse_controller_name(std::string_view text, std::string& reason) {
  ControllerName n;
  n.name = std::string(text);
  std::string_view rest = text;
  if (rest.size() >= kFreeze.size() && rest.substr(rest.size() - kFreeze.size()) == kFreeze) {
    n.freeze = true;
    rest.remove_suffix(kFreeze.size());
  }
  if (const auto plus = rest.find('+'); plus != std::string_view::npos) {
    // The only suffix is +freeze (docs/controller.md#law-names).
    reason = fmt::format("'{}': unknown suffix '{}' (allowed: {}, at the end of the name)", n.name,
                         rest.substr(plus), kFreeze);
    return std::nullopt;
  }
  const auto colon = rest.find(':');
  n.type = std::string(rest.substr(0, colon));
  const std::vector<std::string> types = controller_type_list();
  if (std::find(types.begin(), types.end(), n.type) == types.end()) {
    // A name without ':' or '+' is reported as written (the common case: a typo).
    const std::string shown = (colon == std::string_view::npos && !n.freeze) ? n.name : n.type;
    reason = fmt::format("unknown controller '{}' (allowed: {}){}", shown, controller_types(),
                         did_you_mean(shown, types));
    return std::nullopt;
  }
  if (colon != std::string_view::npos) {
    n.adaptation = std::string(rest.substr(colon + 1));
    if (n.type != "astsmc") {
      reason = fmt::format("'{}': only astsmc takes an adaptation (':{}')", n.name, n.adaptation);
      return std::nullopt;
    }
    const std::vector<std::string> laws = words("controller.adaptation");
    if (std::find(laws.begin(), laws.end(), n.adaptation) == laws.end()) {
      reason =
          fmt::format("'{}': unknown adaptation '{}' (allowed: {}){}", n.name, n.adaptation,
                      find_key("controller.adaptation")->allowed, did_you_mean(n.adaptation, laws));
      return std::nullopt;
    }
  }
  return n;
}

ControllerName parse_controller_name(std::string_view text, const std::string& file,
                                     const std::string& key) {
  std::string reason;
  std::optional<ControllerName> n = parse_controller_name(text, reason);
  if (!n) throw InputError(file, key, reason);
  return *n;
}

std::vector<ControllerName> parse_controller_names(const std::vector<std::string>& texts,
                                                   const std::string& file,
                                                   const std::string& key) {
  std::vector<ControllerName> out;
  for (const std::string& t : texts) {
    ControllerName n = parse_controller_name(t, file, key);
    for (const ControllerName& prev : out) {
      if (prev.name == n.name) throw InputError(file, key, fmt::format("'{}' is given twice", t));
    }
    out.push_back(std::move(n));
  }
  return out;
}

LoadedScenario with_controller(const LoadedScenario& base, const ControllerName& n) {
  LoadedScenario out = base;
  if (n.adaptation.empty() && !n.freeze) {
    for (const ControllerType t : {ControllerType::kAstsmc, ControllerType::kStsmc,
                                   ControllerType::kSmc, ControllerType::kPid}) {
      if (to_string(t) == n.type) out.scenario.controller.type = t;
    }
    return out;
  }
  // The resolved scenario printed and read back with the name's overrides: the schema
  // validates every value the name sets.
  out.scenario = parse_scenario(to_yaml(base.scenario), base.source, n.overrides());
  return out;
}

}  // namespace quadtwist::study
