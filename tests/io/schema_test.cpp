// The schema of the scenario keys (quadtwist/io/schema.hpp; docs/scenario-reference.md) against the
// parser and the printer: every key the printer writes is in the table and every key in the table
// is written and accepted; each declared range is enforced at its ends; the declared defaults are
// the parsed ones; --set of an unknown key suggests the nearest; the key table of
// docs/scenario-reference.md is the one `quadtwist show --keys --format md` prints.
#include "quadtwist/io/schema.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "quadtwist/campaign/campaign.hpp"
#include "quadtwist/io/presets.hpp"
#include "quadtwist/io/scenario_io.hpp"
#include "quadtwist/plant/plant.hpp"
#include "test_util.hpp"

namespace quadtwist {
namespace {

/// Every path of the resolved YAML: sections, lists and leaves; list elements as [i].
void flatten(const YAML::Node& n, const std::string& path, std::map<std::string, YAML::Node>& out) {
  if (!path.empty()) out[path] = n;
  // `requirements` maps names of the user's to formulas (docs/requirements.md): one key.
  if (path == "requirements") return;
  if (n.IsMap()) {
    for (const auto& kv : n) {
      const std::string key = kv.first.Scalar();
      flatten(kv.second, path.empty() ? key : path + "." + key, out);
    }
  } else if (n.IsSequence()) {
    // Elements of a list of maps: their keys as PATH[i].KEY.
    for (const auto& e : n) {
      // A list of vectors (wind.profile.values): its elements as PATH[i].
      if (e.IsSequence()) out.insert_or_assign(path + "[i]", static_cast<const YAML::Node&>(e));
      if (!e.IsMap()) continue;
      for (const auto& kv : e) flatten(kv.second, path + "[i]." + kv.first.Scalar(), out);
    }
  }
}

std::map<std::string, YAML::Node> resolved(const std::string& yaml,
                                           const std::vector<std::string>& sets = {}) {
  std::map<std::string, YAML::Node> out;
  flatten(YAML::Load(to_yaml(parse_scenario(yaml, "test.yaml", sets))), "", out);
  return out;
}

/// Scenarios that between them print every key: each preset, each controller, reference,
/// yaw, term and layer type, and the optional keys set.
/// The MuJoCo plant with the shipped paper vehicle (docs/model.md#mujoco), as a `plant` value.
std::string mujoco_plant() {
  return fmt::format("{{model: mujoco, mujoco: {{file: {}/vehicles/paper.xml, body: quadrotor}}}}",
                     QUADTWIST_SOURCE_DIR);
}
std::string mujoco_variant() { return "plant: " + mujoco_plant() + "\n"; }

/// Keys only a build with MuJoCo reads (a build without it refuses plant.model: mujoco).
bool needs_mujoco(std::string_view path) {
  return path.starts_with("plant.mujoco") && !mujoco_available();
}

std::vector<std::string> variants() {
  std::vector<std::string> v;
  for (const Preset& p : presets()) {
    std::string yaml(p.yaml);
    if (yaml.find("model: mujoco") != std::string::npos) {
      if (!mujoco_available()) continue;
      // A preset's relative MJCF path is read from the project's folder; these texts are read
      // as a file's.
      const auto at = yaml.find("file: vehicles/");
      if (at != std::string::npos) {
        yaml.insert(at + 6, std::string(QUADTWIST_SOURCE_DIR) + "/");
      }
    }
    v.push_back(yaml);
  }
  if (mujoco_available()) v.push_back(mujoco_variant());
  for (const char* c : {"astsmc", "stsmc", "smc", "pid"})
    v.push_back(fmt::format("controller: {{type: {}}}\n", c));
  v.emplace_back("reference: {type: lemniscate}\n");
  v.emplace_back("reference: {type: setpoint}\n");
  v.emplace_back("reference: {yaw: {type: sine}}\n");
  v.emplace_back(
      "name: n\ndescription: d\n"
      "disturbance: [{type: sine}, {type: step, t_off: 5}]\n"
      "controller: {max_tilt: 0.5, adaptation: shtessel}\n"
      "wind: {gusts: [{}], turbulence: {model: dryden, airspeed: 3, heading: 0.1},\n"
      "       profile: {times: [0, 1], values: [[0, 0, 0], [1, 2, 0]]}}\n"
      "actuators: {model: rotors, layout: plus, allocation: clip}\n"
      "sensors: {model: noisy}\n"
      "faults: [{type: thrust_limit, scale: 0.5, t_end: 2},"
      " {type: sensor_dropout, channel: rates}]\n"
      "requirements: {tracks: \"always[5, inf] (e_p <= 0.05)\"}\n");
  return v;
}

bool is_leaf(const KeyInfo& k) { return k.type != KeyType::kSection && k.type != KeyType::kList; }

TEST(Schema, PathsAreUniqueAndEveryParentIsDeclaredFirst) {
  std::set<std::string_view> seen;
  for (const KeyInfo& k : scenario_keys()) {
    EXPECT_TRUE(seen.insert(k.path).second) << "twice: " << k.path;
    std::string_view parent =
        k.path.substr(0, k.path.rfind('.') == std::string_view::npos ? 0 : k.path.rfind('.'));
    if (parent.ends_with("[i]")) parent.remove_suffix(3);
    if (!parent.empty()) {
      EXPECT_TRUE(seen.count(parent)) << k.path << ": parent after it";
    }
    EXPECT_FALSE(k.doc.empty()) << k.path;
    if (k.type == KeyType::kEnum) {
      EXPECT_FALSE(k.noun.empty()) << k.path;
    }
    if (k.type == KeyType::kVector) {
      EXPECT_GT(k.size, 0) << k.path;
    }
    if (!k.when.empty()) {
      EXPECT_NE(find_key(k.when), nullptr) << k.path << ": when " << k.when;
    }
    EXPECT_EQ(find_key(k.path), &k);
  }
  EXPECT_GT(scenario_keys().size(), 100u);
}

TEST(Schema, EveryPrintedKeyIsInTheSchemaWithItsShape) {
  for (const std::string& yaml : variants()) {
    SCOPED_TRACE(yaml);
    for (const auto& [path, node] : resolved(yaml)) {
      const KeyInfo* k = find_key(path);
      ASSERT_NE(k, nullptr) << "printed but not in the schema: " << path;
      if (node.IsNull()) {
        EXPECT_TRUE(k->nullable) << path;
      } else if (node.IsSequence()) {
        if (k->type == KeyType::kVector) {
          EXPECT_EQ(static_cast<int>(node.size()), k->size) << path;
        } else {
          EXPECT_EQ(k->type, KeyType::kList) << path;
        }
      } else if (node.IsMap()) {
        EXPECT_EQ(k->type, KeyType::kSection) << path;
      } else {
        EXPECT_TRUE(is_leaf(*k) && k->type != KeyType::kVector) << path;
      }
    }
  }
}

TEST(Schema, EveryKeyIsPrintedBySomeVariant) {
  std::set<std::string> printed;
  for (const std::string& yaml : variants()) {
    for (const auto& [path, node] : resolved(yaml)) printed.insert(path);
  }
  for (const KeyInfo& k : scenario_keys()) {
    if (needs_mujoco(k.path)) continue;
    EXPECT_TRUE(printed.count(std::string(k.path))) << "never printed: " << k.path;
  }
}

/// `--set`s that give key `k` the value `v` (YAML text) in a scenario where it applies.
std::vector<std::string> sets_for(const KeyInfo& k, const std::string& v) {
  std::vector<std::string> sets;
  const std::string path(k.path);
  if (const auto br = path.find("[i]."); br != std::string::npos) {
    // A key of a list of maps: the whole list with one element.
    const std::string list = path.substr(0, br), key = path.substr(br + 4);
    if (list == "faults") {
      // An element of its type with every required field (rotor faults need rotors).
      const std::string type = key == "type"                              ? v
                               : key == "rotor" || key == "effectiveness" ? "rotor"
                               : key == "scale"                           ? "thrust_limit"
                                                                          : "sensor_dropout";
      std::map<std::string, std::string> fields = {{"type", type}};
      if (type == "rotor") fields.insert({{"rotor", "1"}, {"effectiveness", "1"}});
      if (type == "thrust_limit") fields.insert({"scale", "1"});
      if (type == "sensor_dropout") fields.insert({"channel", "position"});
      fields[key] = v;
      std::string elem;
      for (const auto& [f, x] : fields)
        elem += fmt::format("{}{}: {}", elem.empty() ? "" : ", ", f, x);
      return {"actuators.model=rotors", fmt::format("faults=[{{{}}}]", elem)};
    }
    const std::string type =
        list == "disturbance" ? (key == "t_on" || key == "t_off" ? "step" : "sine") : "";
    std::string elem = key == "type" ? "" : fmt::format("{}: {}", key, v);
    if (!type.empty() && key != "type") elem = fmt::format("type: {}, {}", type, elem);
    if (key == "type") elem = fmt::format("type: {}", v);
    sets.push_back(fmt::format("{}=[{{{}}}]", list, elem));
    return sets;
  }
  if (path == "wind.profile.values[i]") {  // an element of the list of vectors
    return {"wind.profile={times: [0, 1], values: [[0, 0, 0], [0, 0, 0]]}",
            "wind.profile.values[1]=[1, 2, 3]"};
  }
  if (path.starts_with("plant.mujoco")) {  // the model and its body, then the key
    sets.push_back("plant=" + mujoco_plant());
    if (path == "plant.mujoco.file") return {sets.back()};
    if (path == "plant.mujoco.body") return {sets.back(), "plant.mujoco.body=quadrotor"};
  } else if (k.exclusive) {
    const std::string_view first = k.when_values.substr(0, k.when_values.find(' '));
    sets.push_back(fmt::format("{}={}", k.when, first));
  }
  sets.push_back(fmt::format("{}={}", path, v));
  return sets;
}

/// A valid value of a leaf key: its default, else one inside its range.
std::string valid_value(const KeyInfo& k) {
  if (!k.default_value.empty()) return std::string(k.default_value);
  if (k.type == KeyType::kString) return "text";
  if (k.type == KeyType::kEnum) return std::string(enum_words(k).front());
  if (k.type == KeyType::kVector) return "5";  // t_off: after t_on = 0
  if (k.range.has_upper()) return fmt::format("{}", k.range.upper);
  return "1";
}

TEST(Schema, EveryKeyIsAcceptedByTheParser) {
  for (const KeyInfo& k : scenario_keys()) {
    if (!is_leaf(k) || needs_mujoco(k.path)) continue;
    const auto sets = sets_for(k, valid_value(k));
    SCOPED_TRACE(fmt::format("{}", fmt::join(sets, " ")));
    EXPECT_NO_THROW((void)parse_scenario("", "test.yaml", sets));
  }
}

TEST(Schema, EverySectionRejectsAKeyNotInTheSchema) {
  for (const KeyInfo& k : scenario_keys()) {
    if (k.type != KeyType::kSection || needs_mujoco(k.path)) continue;
    const std::string path(k.path);
    // Its keys are the user's requirement names (docs/requirements.md).
    if (path == "requirements") continue;
    std::string yaml = "{bogus: 1}";
    // Nest {bogus: 1} under the section's path.
    std::string rest = path;
    std::vector<std::string> parts;
    for (std::size_t dot; (dot = rest.find('.')) != std::string::npos; rest = rest.substr(dot + 1))
      parts.push_back(rest.substr(0, dot));
    parts.push_back(rest);
    for (auto it = parts.rbegin(); it != parts.rend(); ++it)
      yaml = fmt::format("{{{}: {}}}", *it, yaml);
    SCOPED_TRACE(yaml);
    try {
      (void)parse_scenario(yaml, "test.yaml");
      ADD_FAILURE() << "accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.key(), path + ".bogus");
      EXPECT_NE(e.reason().find("unknown key"), std::string::npos) << e.what();
    }
  }
}

/// Other keys a value at the edge of a range needs to be valid on its own.
std::vector<std::string> context_for(std::string_view path) {
  if (path == "duration") return {"sample_time=1e-9"};
  if (path == "sample_time") return {"duration=1e-9"};
  if (path == "vehicle.gravity" || path == "controller.model.gravity")
    return {"controller.thrust_floor=1"};
  // A loop's rate must divide the sample rate: 1e-9 Hz does at Ts = 1 s (10^9 samples).
  if (path == "controller.position_rate" || path == "controller.attitude_rate")
    return {"sample_time=1"};
  return {};
}

/// The key path of element 0 (vectors) in the error, with list indices concrete.
std::string error_key(const KeyInfo& k) {
  std::string p(k.path);
  if (const auto br = p.find("[i]"); br != std::string::npos) p.replace(br, 3, "[0]");
  return k.type == KeyType::kVector ? p + "[0]" : p;
}

TEST(Schema, EachRangeIsEnforcedAtItsEnds) {
  int checked = 0;
  for (const KeyInfo& k : scenario_keys()) {
    if (!is_leaf(k) || !k.range.bounded() || k.type == KeyType::kSeed) continue;
    const KeyRange& r = k.range;
    const bool integral = k.type == KeyType::kInteger;
    auto eps = [&](double at) { return integral ? 1.0 : 1e-9 * std::max(1.0, std::abs(at)); };
    std::vector<std::pair<double, double>> ends;  // (just outside, just inside)
    if (r.has_lower()) {
      ends.emplace_back(r.lower_open ? r.lower : r.lower - eps(r.lower),
                        r.lower_open ? r.lower + eps(r.lower) : r.lower);
    }
    if (r.has_upper()) {
      ends.emplace_back(r.upper_open ? r.upper : r.upper + eps(r.upper),
                        r.upper_open ? r.upper - eps(r.upper) : r.upper);
    }
    for (const auto& [out, in] : ends) {
      auto text = [&](double v) {
        const std::string x = fmt::format("{}", v);
        return k.type == KeyType::kVector && !k.scalar_ok
                   ? fmt::format("[{}]", fmt::join(std::vector<std::string>(k.size, x), ", "))
                   : x;
      };
      std::vector<std::string> bad = context_for(k.path), good = bad;
      for (const std::string& s : sets_for(k, text(out))) bad.push_back(s);
      for (const std::string& s : sets_for(k, text(in))) good.push_back(s);
      SCOPED_TRACE(fmt::format("{}: outside {}, inside {}", k.path, out, in));
      const auto why = check_range(k, out, k.type == KeyType::kVector ? 0 : -1);
      ASSERT_TRUE(why.has_value());
      EXPECT_FALSE(check_range(k, in).has_value());
      try {
        (void)parse_scenario("", "test.yaml", bad);
        ADD_FAILURE() << "accepted " << out;
      } catch (const InputError& e) {
        EXPECT_EQ(e.key(), error_key(k)) << e.what();
        EXPECT_EQ(e.reason(), *why) << e.what();
        EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
      }
      EXPECT_NO_THROW((void)parse_scenario("", "test.yaml", good));
      ++checked;
    }
  }
  EXPECT_GT(checked, 40);
}

TEST(Schema, CheckRangeMessages) {
  EXPECT_EQ(*check_range(*find_key("vehicle.mass"), 0.0), "must be positive, got 0");
  EXPECT_EQ(*check_range(*find_key("controller.alpha1"), 1.0), "must lie in (0, 1) (eq. 9), got 1");
  EXPECT_EQ(*check_range(*find_key("controller.beta1"), -1.0, 3),
            "must be non-negative (phi axis), got -1");
  EXPECT_EQ(*check_range(*find_key("controller.max_tilt"), 2.0),
            "must lie in (0, pi/2] rad, got 2");
  EXPECT_EQ(*check_range(*find_key("substeps"), 0.0), "must be a positive integer, got 0");
  EXPECT_EQ(*check_range(*find_key("substeps"), 1.5), "must be an integer, got 1.5");
  EXPECT_FALSE(check_range(*find_key("reference.omega"), -1e300).has_value());
  EXPECT_FALSE(check_range(*find_key("seed"), 0.0).has_value());
  EXPECT_TRUE(check_range(*find_key("seed"), -1.0).has_value());
}

TEST(Schema, SeedRangeIsEnforced) {
  EXPECT_NO_THROW((void)parse_scenario("seed: 0\n", "t.yaml"));
  EXPECT_NO_THROW((void)parse_scenario("seed: 18446744073709551615\n", "t.yaml"));
  for (const char* bad : {"seed: -1\n", "seed: 18446744073709551616\n", "seed: 1.5\n"}) {
    EXPECT_THROW((void)parse_scenario(bad, "t.yaml"), InputError) << bad;
  }
}

/// The numbers of a YAML value, a scalar broadcast to `size` elements.
std::vector<double> numbers(const YAML::Node& n, int size) {
  std::vector<double> v;
  if (n.IsSequence()) {
    for (const auto& e : n) v.push_back(e.as<double>());
  } else {
    v.assign(static_cast<std::size_t>(std::max(size, 1)), n.as<double>());
  }
  return v;
}

TEST(Schema, DeclaredDefaultsAreTheParsedDefaults) {
  // Defaults: of `paper`, and of the other reference, yaw and term types.
  std::map<std::string, YAML::Node> defaults;
  for (const char* yaml : {"{}", "reference: {type: lemniscate}", "reference: {type: setpoint}",
                           "reference: {yaw: {type: sine}}", "disturbance: [{type: sine}]",
                           "disturbance: [{type: step}]", "wind: {gusts: [{}]}",
                           "faults: [{type: sensor_dropout, channel: rates}]", "mujoco"}) {
    if (std::string_view(yaml) == "mujoco" && !mujoco_available()) continue;
    for (auto& [path, node] :
         resolved(std::string_view(yaml) == "mujoco" ? mujoco_variant() : std::string(yaml))) {
      // Every variant but the term ones has the paper's sine term, not a term's defaults.
      if (path.starts_with("disturbance") != std::string_view(yaml).starts_with("disturbance"))
        continue;
      if (path == "wind.gusts" && std::string(yaml) != "{}") continue;
      defaults.emplace(path, node);
    }
  }
  int checked = 0;
  for (const KeyInfo& k : scenario_keys()) {
    if (k.default_value.empty() || needs_mujoco(k.path)) continue;
    SCOPED_TRACE(k.path);
    const auto it = defaults.find(std::string(k.path));
    ASSERT_NE(it, defaults.end());
    const YAML::Node declared = YAML::Load(std::string(k.default_value));
    if (k.type == KeyType::kEnum || k.type == KeyType::kString) {
      EXPECT_EQ(it->second.Scalar(), declared.Scalar());
    } else if (k.type == KeyType::kList) {
      EXPECT_EQ(it->second.size(), declared.size());
    } else {
      EXPECT_EQ(numbers(it->second, k.size), numbers(declared, k.size));
    }
    ++checked;
  }
  EXPECT_GT(checked, 100);
}

TEST(Schema, ModelKeysHaveTheVehicleRanges) {
  for (const char* key : {"mass", "drag", "rot_drag", "inertia", "gravity"}) {
    const KeyInfo* v = find_key(fmt::format("vehicle.{}", key));
    const KeyInfo* m = find_key(fmt::format("controller.model.{}", key));
    ASSERT_TRUE(v && m) << key;
    EXPECT_EQ(v->range.lower, m->range.lower);
    EXPECT_EQ(v->range.lower_open, m->range.lower_open);
    EXPECT_EQ(v->unit, m->unit);
  }
}

TEST(Schema, FindKeyNormalizesListIndices) {
  EXPECT_EQ(find_key("disturbance[3].omega"), find_key("disturbance[i].omega"));
  EXPECT_EQ(find_key("wind.gusts[0].rise"), find_key("wind.gusts[i].rise"));
  EXPECT_EQ(find_key("vehicle.inertia[0]"), nullptr);  // an element, not a key
  EXPECT_EQ(find_key("vehicle.mas"), nullptr);
  EXPECT_EQ(nearest_key("vehicle.mas"), "vehicle.mass");
  EXPECT_EQ(nearest_key("wind.turbulence.w2O"), "wind.turbulence.w20");
  EXPECT_EQ(nearest_key("vehicle.inertai", is_numeric_key), "vehicle.inertia");
  EXPECT_EQ(nearest_key("completely.different.thing.altogether"), "");
}

TEST(Schema, ChildKeysFollowTheTypeOfTheSection) {
  auto joined = [](std::string_view path, std::string_view sel) {
    return fmt::format("{}", fmt::join(child_keys(path, sel), ", "));
  };
  EXPECT_EQ(joined("reference", "helix"), "type, center, radius, omega, z0, climb_rate, yaw");
  EXPECT_EQ(joined("reference", "lemniscate"), "type, center, amplitude, omega, z0, yaw");
  EXPECT_EQ(joined("reference", "setpoint"), "type, position, yaw");
  EXPECT_EQ(joined("disturbance[0]", "step"), "type, offset, t_on, t_off");
  EXPECT_EQ(joined("", ""),
            "name, description, duration, sample_time, substeps, vehicle, plant, initial_state, "
            "reference, disturbance, controller, metrics, output, seed, wind, actuators, sensors, "
            "faults, requirements");
  EXPECT_EQ(joined("faults[1]", "rotor"), "type, rotor, effectiveness, t_start, t_end");
}

TEST(Schema, SetOfAnUnknownKeySuggestsTheNearest) {
  try {
    (void)parse_scenario("", "preset paper", {"controller.bta1=2"});
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "preset paper (--set controller.bta1=2): controller.bta1: unknown key (did you "
              "mean 'controller.beta1'?)");
  }
  try {
    (void)parse_scenario("", "preset paper", {"disturbance.0.amplitude=1"});
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "disturbance.0.amplitude");
    EXPECT_NE(e.reason().find("unknown key"), std::string::npos) << e.what();
  }
  // The CLI: exit 2, one line.
  const auto r = test::run_cli("show paper --set vehicle.mas=2");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err,
            "error: preset paper (--set vehicle.mas=2): vehicle.mas: unknown key (did you mean "
            "'vehicle.mass'?)\n");
  // Sections and keys of any type are accepted.
  EXPECT_NO_THROW((void)parse_scenario(
      "", "p", {"controller={mu: 0.05}", "reference.yaw.type=sine", "controller.model.mass=2"}));
}

TEST(Schema, ShowKeysPrintsEveryKey) {
  const auto text = test::run_cli("show --keys");
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_EQ(text.out, keys_table("text"));
  for (const KeyInfo& k : scenario_keys()) {
    EXPECT_NE(text.out.find(std::string(k.path) + " "), std::string::npos) << k.path;
  }
  const auto md = test::run_cli("show --keys --format md");
  ASSERT_EQ(md.exit_code, 0) << md.err;
  EXPECT_EQ(md.out, keys_table("md"));
  EXPECT_EQ(test::run_cli("show").exit_code, 2);
  EXPECT_EQ(test::run_cli("show --keys --format html").exit_code, 2);
}

/// The reason campaign `vary: {PATH: DIST}` over the paper preset fails with ("" = accepted).
std::string vary_error(const std::string& path, const std::string& dist = "{uniform: [0, 1]}") {
  try {
    (void)campaign::parse_campaign(
        fmt::format("campaign: {{base: paper, flights: 2, vary: {{'{}': {}}}}}\n", path, dist),
        "c.yaml", {}, false);
    return "";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "campaign.vary." + path) << e.what();
    return e.reason();
  }
}

TEST(Schema, CampaignVaryResolvesPathsThroughTheSchema) {
  // Every numeric key that the paper preset uses can vary, with its elements.
  for (const KeyInfo& k : scenario_keys()) {
    if (!is_numeric_key(k) || k.path.find("[i]") != std::string_view::npos ||
        (k.exclusive && !k.when_values.starts_with("helix") &&
         !k.when_values.starts_with("constant"))) {
      continue;
    }
    EXPECT_EQ(vary_error(std::string(k.path), "{choice: [1]}"), "") << k.path;
    if (k.type == KeyType::kVector) {
      EXPECT_EQ(vary_error(fmt::format("{}[{}]", k.path, k.size - 1), "{choice: [1]}"), "");
      EXPECT_NE(vary_error(fmt::format("{}[{}]", k.path, k.size)).find("out of range"),
                std::string::npos);
    }
  }
  EXPECT_EQ(vary_error("vehicle.mas"),
            "'vehicle.mas' is not a numeric scenario key (did you mean "
            "'vehicle.mass'?)");
  EXPECT_EQ(vary_error("controller.adaptation"),
            "'controller.adaptation' is not numeric (it is one of paper, shtessel, dual_layer, "
            "barrier)");
  EXPECT_EQ(vary_error("wind.gusts"), "'wind.gusts' is not numeric (it is a list)");
  // Keys inside lists of maps (terms, gusts, faults) vary by element index, when the base
  // scenario has that element (the paper has one disturbance term and no gust).
  EXPECT_EQ(vary_error("disturbance[0].amplitude[2]", "{choice: [1]}"), "");
  EXPECT_EQ(vary_error("disturbance[0].omega", "{choice: [1]}"), "");
  EXPECT_EQ(vary_error("wind.gusts[0].rise"),
            "no element wind.gusts[0]: the base scenario's 'wind.gusts' has 0 elements");
  EXPECT_NE(vary_error("wind.gusts[i].rise").find("not a numeric scenario key"), std::string::npos);
  EXPECT_EQ(vary_error("reference.amplitude"),
            "'reference.amplitude' does not apply to the base scenario (only with "
            "reference.type: lemniscate)");
  EXPECT_NE(vary_error("seed").find("cannot be varied"), std::string::npos);
}

// The doc-sync check: docs/scenario-reference.md holds the generated key table between its
// markers, byte for byte.
TEST(Schema, ScenarioReferenceIsInSyncWithTheSchema) {
  const std::string doc =
      test::read_text(std::filesystem::path(QUADTWIST_SOURCE_DIR) / "docs/scenario-reference.md");
  const std::string begin =
      "<!-- BEGIN keys: generated by `quadtwist show --keys --format md` -->\n";
  const std::string end = "<!-- END keys -->";
  const auto b = doc.find(begin), e = doc.find(end);
  ASSERT_NE(b, std::string::npos) << "docs/scenario-reference.md has no line " << begin;
  ASSERT_NE(e, std::string::npos) << "docs/scenario-reference.md has no line " << end;
  const std::string block = doc.substr(b + begin.size(), e - b - begin.size());
  EXPECT_TRUE(block == "\n" + keys_table("md") + "\n")
      << "docs/scenario-reference.md's key table differs from the schema "
         "(src/io/schema_table.inc). Regenerate it with:\n  python3 "
         "tests/io/update_scenario_reference.py --quadtwist BUILD_DIR/quadtwist";
}

}  // namespace
}  // namespace quadtwist
