#include "scenario_faults.hpp"

namespace quadtwist::detail {

namespace {

/// The field `field` of fault `e`, which every fault of its type must give.
YAML::Node required(const Reader& r, const YAML::Node& e, const std::string& path,
                    const char* field, const std::string& type) {
  YAML::Node v = e[field];
  if (!v) {
    r.fail(fmt::format("{}.{}", path, field),
           fmt::format("missing (required for a {} fault)", type));
  }
  return v;
}

}  // namespace

void read_faults(const Reader& r, const YAML::Node& n, Scenario& sc) {
  sc.faults.clear();  // lists replace
  if (n.IsNull()) return;
  if (!n.IsSequence()) {
    r.fail("faults", fmt::format("expected a list of faults, got {}", describe_node(n)));
  }
  for (std::size_t i = 0; i < n.size(); ++i) {
    const YAML::Node e = n[i];
    const std::string path = fmt::format("faults[{}]", i);
    r.require_map(e, path);
    if (!e["type"]) {
      r.fail(path + ".type",
             fmt::format("missing (allowed: {})", Reader::info("faults[i].type").allowed));
    }
    const std::string type = r.key_word(e["type"], path + ".type");
    r.check_section(e, path, type, fmt::format(" for a {} fault", type));
    FaultParams f;
    if (type == "rotor") {
      f.type = FaultType::kRotor;
      // An integer in [1, 4], checked by the schema's range (integrality included).
      f.rotor =
          static_cast<int>(r.key_number(required(r, e, path, "rotor", type), path + ".rotor"));
      f.effectiveness =
          r.key_number(required(r, e, path, "effectiveness", type), path + ".effectiveness");
    } else if (type == "thrust_limit") {
      f.type = FaultType::kThrustLimit;
      f.scale = r.key_number(required(r, e, path, "scale", type), path + ".scale");
    } else {
      f.type = FaultType::kSensorDropout;
      const std::string c = r.key_word(required(r, e, path, "channel", type), path + ".channel");
      f.channel = c == "position"   ? FaultChannel::kPosition
                  : c == "velocity" ? FaultChannel::kVelocity
                  : c == "attitude" ? FaultChannel::kAttitude
                                    : FaultChannel::kRates;
    }
    if (auto v = e["t_start"]) f.t_start = r.key_number(v, path + ".t_start");
    if (auto v = e["t_end"]; v && !v.IsNull()) {
      f.t_end = r.key_number(v, path + ".t_end");
      if (!(*f.t_end > f.t_start)) {
        r.fail_related(path + ".t_end", {path + ".t_end", path + ".t_start"},
                       fmt::format("must be greater than t_start ({} <= {})", *f.t_end, f.t_start));
      }
    }
    if (f.type != FaultType::kSensorDropout && sc.actuators.model != ActuatorModel::kRotors) {
      r.fail_related(path + ".type", {path + ".type", "actuators.model"},
                     fmt::format("a {} fault needs actuators.model: rotors (the ideal actuators "
                                 "have no rotor to fail)",
                                 type));
    }
    sc.faults.push_back(f);
  }
}

void add_faults(YNode& root, const Scenario& sc) {
  YNode faults = list(/*flow=*/false);
  for (const FaultParams& f : sc.faults) {
    YNode e = map(/*flow=*/true);
    e.add("type", plain(std::string(to_string(f.type))));
    switch (f.type) {
      case FaultType::kRotor:
        e.add("rotor", plain(fmt::format("{}", f.rotor)));
        e.add("effectiveness", number(f.effectiveness));
        break;
      case FaultType::kThrustLimit:
        e.add("scale", number(f.scale));
        break;
      case FaultType::kSensorDropout:
        e.add("channel", plain(std::string(to_string(f.channel))));
        break;
    }
    e.add("t_start", number(f.t_start));
    e.add("t_end", f.t_end ? number(*f.t_end) : plain("null"));
    faults.items.push_back(std::move(e));
  }
  root.add("faults", std::move(faults));
}

}  // namespace quadtwist::detail
