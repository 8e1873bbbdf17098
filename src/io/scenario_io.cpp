#include "quadtwist/io/scenario_io.hpp"

#include <fmt/format.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <string_view>

#include "quadtwist/io/presets.hpp"
#include "quadtwist/io/schema.hpp"
#include "reader.hpp"
#include "scenario_faults.hpp"
#include "scenario_layers.hpp"

namespace quadtwist {

InputError::InputError(std::string file, std::string key, std::string reason)
    : std::runtime_error(key.empty() ? fmt::format("{}: {}", file, reason)
                                     : fmt::format("{}: {}: {}", file, key, reason)),
      file_(std::move(file)),
      key_(std::move(key)),
      reason_(std::move(reason)) {}

namespace {

using namespace detail;

// Sections ------------------------------------------------------------------------------

/// Reads the vehicle-parameter keys of `n` into `p`; returns whether rot_drag was given.
bool read_vehicle_params(const Reader& r, const YAML::Node& n, const std::string& path,
                         VehicleParams& p, bool& drag_given) {
  bool rot_given = false;
  drag_given = false;
  // Shapes and ranges: the schema's vehicle.* and controller.model.* keys.
  if (auto v = n["mass"]) p.mass = r.key_number(v, path + ".mass");
  if (auto v = n["drag"]) {
    p.drag = r.key_number(v, path + ".drag");
    drag_given = true;
  }
  if (auto v = n["rot_drag"]) {
    p.rot_drag = r.key_number(v, path + ".rot_drag");
    rot_given = true;
  }
  if (auto v = n["inertia"]) p.inertia = r.key_vec<3>(v, path + ".inertia");
  if (auto v = n["gravity"]) p.gravity = r.key_number(v, path + ".gravity");
  return rot_given;
}

void read_vehicle(const Reader& r, const YAML::Node& n, Scenario& sc) {
  r.check_section(n, "vehicle");
  bool drag_given = false;
  const bool rot_given = read_vehicle_params(r, n, "vehicle", sc.vehicle, drag_given);
  if (!rot_given)
    sc.vehicle.rot_drag =
        sc.vehicle.drag;  // docs/model.md#equations-of-motion: rot_drag follows drag
  if (auto v = n["coupling"]) {
    const std::string c = r.key_word(v, "vehicle.coupling");
    sc.coupling = c == "attitude" ? Coupling::kAttitude : Coupling::kNone;
  }
}

void read_initial_state(const Reader& r, const YAML::Node& n, Scenario& sc) {
  r.check_section(n, "initial_state");
  InitialState& s = sc.initial_state;
  if (auto v = n["position"]) s.position = r.key_vec<3>(v, "initial_state.position");
  if (auto v = n["velocity"]) s.velocity = r.key_vec<3>(v, "initial_state.velocity");
  if (auto v = n["attitude"]) s.attitude = r.key_vec<3>(v, "initial_state.attitude");
  if (auto v = n["rates"]) s.rates = r.key_vec<3>(v, "initial_state.rates");
}

void read_yaw(const Reader& r, const YAML::Node& n, YawParams& y) {
  const std::string path = "reference.yaw";
  r.require_map(n, path);
  if (auto t = n["type"]) {
    const std::string type = r.key_word(t, path + ".type");
    YawParams fresh;
    fresh.type = type == "constant" ? YawType::kConstant : YawType::kSine;
    if (fresh.type != y.type)
      y = fresh;  // docs/scenario-reference.md: a new type starts from its defaults
  }
  // The keys of each yaw type: the schema's `when: reference.yaw.type`.
  if (y.type == YawType::kConstant) {
    r.check_section(n, path, "constant", " for yaw type constant");
    if (auto v = n["value"]) y.value = r.key_number(v, path + ".value");
  } else {
    r.check_section(n, path, "sine", " for yaw type sine");
    if (auto v = n["offset"]) y.offset = r.key_number(v, path + ".offset");
    if (auto v = n["amplitude"]) y.amplitude = r.key_number(v, path + ".amplitude");
    if (auto v = n["omega"]) y.omega = r.key_number(v, path + ".omega");
  }
}

void read_reference(const Reader& r, const YAML::Node& n, Scenario& sc) {
  const std::string path = "reference";
  r.require_map(n, path);
  ReferenceParams& ref = sc.reference;
  if (auto t = n["type"]) {
    const std::string type = r.key_word(t, path + ".type");
    ReferenceParams fresh;
    fresh.type = type == "helix"        ? ReferenceType::kHelix
                 : type == "lemniscate" ? ReferenceType::kLemniscate
                                        : ReferenceType::kSetpoint;
    if (fresh.type != ref.type) ref = fresh;
  }
  // The keys of each reference type: the schema's `when: reference.type`.
  switch (ref.type) {
    case ReferenceType::kHelix:
      r.check_section(n, path, "helix", " for reference type helix");
      if (auto v = n["radius"]) ref.radius = r.key_number(v, path + ".radius");
      if (auto v = n["climb_rate"]) ref.climb_rate = r.key_number(v, path + ".climb_rate");
      break;
    case ReferenceType::kLemniscate:
      r.check_section(n, path, "lemniscate", " for reference type lemniscate");
      if (auto v = n["amplitude"]) ref.amplitude = r.key_number(v, path + ".amplitude");
      break;
    case ReferenceType::kSetpoint:
      r.check_section(n, path, "setpoint", " for reference type setpoint");
      if (auto v = n["position"]) ref.position = r.key_vec<3>(v, path + ".position");
      break;
  }
  if (ref.type != ReferenceType::kSetpoint) {
    if (auto v = n["center"]) ref.center = r.key_vec<2>(v, path + ".center");
    if (auto v = n["omega"]) ref.omega = r.key_number(v, path + ".omega");
    if (auto v = n["z0"]) ref.z0 = r.key_number(v, path + ".z0");
  }
  if (auto v = n["yaw"]) read_yaw(r, v, ref.yaw);
}

void read_disturbance(const Reader& r, const YAML::Node& n, Scenario& sc) {
  sc.disturbance.clear();  // docs/scenario-reference.md: lists replace
  if (n.IsNull()) return;
  if (!n.IsSequence()) {
    r.fail("disturbance", fmt::format("expected a list of terms, got {}", describe_node(n)));
  }
  for (std::size_t i = 0; i < n.size(); ++i) {
    const YAML::Node t = n[i];
    const std::string path = fmt::format("disturbance[{}]", i);
    r.require_map(t, path);
    if (!t["type"]) {
      r.fail(path + ".type",
             fmt::format("missing (allowed: {})", Reader::info("disturbance[i].type").allowed));
    }
    const std::string type = r.key_word(t["type"], path + ".type");
    DisturbanceTerm term;
    // The keys of each term type: the schema's `when: disturbance[i].type`.
    if (type == "sine") {
      term.type = DisturbanceType::kSine;
      r.check_section(t, path, "sine", " for a sine term");
      if (auto v = t["amplitude"]) term.amplitude = r.key_vec<6>(v, path + ".amplitude");
      if (auto v = t["omega"]) term.omega = r.key_vec<6>(v, path + ".omega");
      if (auto v = t["phase"]) term.phase = r.key_vec<6>(v, path + ".phase");
      if (auto v = t["offset"]) term.offset = r.key_vec<6>(v, path + ".offset");
    } else {
      term.type = DisturbanceType::kStep;
      r.check_section(t, path, "step", " for a step term");
      if (auto v = t["offset"]) term.offset = r.key_vec<6>(v, path + ".offset");
      if (auto v = t["t_on"]) term.t_on = r.key_vec<6>(v, path + ".t_on");
      if (auto v = t["t_off"]; v && !v.IsNull()) {
        if (v.IsSequence() && v.size() == 6) {
          // Per axis: a number, or null for "never off".
          for (std::size_t a = 0; a < 6; ++a) {
            term.t_off[static_cast<int>(a)] =
                v[a].IsNull() ? std::numeric_limits<double>::infinity()
                              : r.number(v[a], fmt::format("{}.t_off[{}]", path, a));
          }
        } else {
          term.t_off = r.key_vec<6>(v, path + ".t_off");
        }
        for (int a = 0; a < 6; ++a) {
          if (!(term.t_off[a] > term.t_on[a])) {
            r.fail(
                fmt::format("{}.t_off[{}]", path, a),
                fmt::format("must be greater than t_on ({} <= {})", term.t_off[a], term.t_on[a]));
          }
        }
      }
    }
    sc.disturbance.push_back(term);
  }
}

void read_dual_layer(const Reader& r, const YAML::Node& n, DualLayerParams& d) {
  const std::string path = "controller.dual_layer";
  r.check_section(n, path);
  const std::pair<std::string_view, Vec6*> vecs[] = {
      {"a0", &d.a0},       {"l_init", &d.l_init}, {"margin", &d.margin}, {"r0", &d.r0},
      {"gamma", &d.gamma}, {"l_min", &d.l_min},   {"l_max", &d.l_max},   {"r_max", &d.r_max}};
  for (const auto& [key, value] : vecs) {
    if (auto v = n[std::string(key)]) *value = r.key_vec<6>(v, Reader::sub(path, key));
  }
  if (auto v = n["alpha"]) d.alpha = r.key_number(v, path + ".alpha");
  if (auto v = n["tau"]) d.tau = r.key_number(v, path + ".tau");
}

void read_barrier(const Reader& r, const YAML::Node& n, BarrierParams& b) {
  const std::string path = "controller.barrier";
  r.check_section(n, path);
  const std::pair<std::string_view, Vec6*> vecs[] = {
      {"a0", &b.a0},           {"l_init", &b.l_init},   {"width", &b.width},
      {"l_floor", &b.l_floor}, {"k_reach", &b.k_reach}, {"l_max", &b.l_max}};
  for (const auto& [key, value] : vecs) {
    if (auto v = n[std::string(key)]) *value = r.key_vec<6>(v, Reader::sub(path, key));
  }
}

/// The relations between the keys of the law `adaptation` names (docs/controller.md#dual-layer,
/// #barrier): checked whenever the file names the law, whatever controller.type, so that a
/// valid file stays valid under `--controller astsmc`.
void validate_laws(const Reader& r, const ControllerParams& c) {
  if (c.adaptation != Adaptation::kDualLayer && c.adaptation != Adaptation::kBarrier) return;
  const std::string law = c.adaptation == Adaptation::kDualLayer ? "dual_layer" : "barrier";
  if (c.switching_form == SwitchingForm::kLiteral) {
    r.fail_related("controller.switching_form",
                   {"controller.switching_form", "controller.adaptation"},
                   fmt::format("literal is not defined for adaptation: {} (it adapts the "
                               "integral gain of the integral form)",
                               law));
  }
  const std::string p = "controller." + law;
  auto fail = [&](const std::string& key, int i, const std::string& other, const std::string& why) {
    r.fail_related(fmt::format("{}.{}[{}]", p, key, i), {p + "." + key, p + "." + other},
                   fmt::format("{} ({} axis)", why, kAxisNames[static_cast<std::size_t>(i)]));
  };
  for (int i = 0; i < 6; ++i) {
    if (c.adaptation == Adaptation::kDualLayer) {
      const DualLayerParams& d = c.dual_layer;
      if (d.l_min[i] > d.l_max[i]) {
        fail("l_min", i, "l_max",
             fmt::format("must be ≤ l_max = {:g}, got {:g}", d.l_max[i], d.l_min[i]));
      }
      if (d.l_init[i] < d.l_min[i] || d.l_init[i] > d.l_max[i]) {
        fail("l_init", i, "l_min",
             fmt::format("must lie in [l_min, l_max] = [{:g}, {:g}], got {:g}", d.l_min[i],
                         d.l_max[i], d.l_init[i]));
      }
    } else {
      const BarrierParams& b = c.barrier;
      if (b.l_init[i] > b.l_max[i]) {
        fail("l_init", i, "l_max",
             fmt::format("must be ≤ l_max = {:g}, got {:g}", b.l_max[i], b.l_init[i]));
      }
      if (b.l_floor[i] > b.l_max[i]) {
        fail("l_floor", i, "l_max",
             fmt::format("must be ≤ l_max = {:g}, got {:g}", b.l_max[i], b.l_floor[i]));
      }
    }
  }
}

void read_controller(const Reader& r, const YAML::Node& n, Scenario& sc, bool& floor_given) {
  const std::string path = "controller";
  r.check_section(n, path);
  ControllerParams& c = sc.controller;
  if (auto v = n["type"]) {
    const std::string t = r.key_word(v, path + ".type");
    c.type = t == "astsmc"  ? ControllerType::kAstsmc
             : t == "stsmc" ? ControllerType::kStsmc
             : t == "smc"   ? ControllerType::kSmc
                            : ControllerType::kPid;
  }
  if (auto v = n["alpha1"]) c.alpha1 = r.key_number(v, path + ".alpha1");
  struct Gain {
    std::string_view key;
    Vec6* value;
  };
  const Gain gains[] = {{"beta1", &c.beta1},
                        {"beta2", &c.beta2},
                        {"beta3", &c.beta3},
                        {"omega1", &c.omega1},
                        {"gamma1", &c.gamma1},
                        {"chi", &c.chi},
                        {"epsilon", &c.epsilon},
                        {"lambda1_init", &c.lambda1_init},
                        {"mu", &c.mu},
                        {"lambda1_min", &c.lambda1_min},
                        {"eta", &c.eta},
                        {"lambda1", &c.lambda1},
                        {"lambda2", &c.lambda2},
                        {"k", &c.k},
                        {"boundary_layer", &c.boundary_layer},
                        {"kp", &c.kp},
                        {"ki", &c.ki},
                        {"kd", &c.kd}};
  for (const Gain& g : gains) {
    if (auto v = n[std::string(g.key)]) {
      const std::string key = Reader::sub(path, g.key);
      *g.value = r.key_vec<6>(v, key);
    }
  }
  if (auto v = n["adaptation"]) {
    const std::string a = r.key_word(v, path + ".adaptation");
    c.adaptation = a == "paper"        ? Adaptation::kPaper
                   : a == "shtessel"   ? Adaptation::kShtessel
                   : a == "dual_layer" ? Adaptation::kDualLayer
                                       : Adaptation::kBarrier;
  }
  if (auto v = n["anti_windup"]) {
    const std::string a = r.key_word(v, path + ".anti_windup");
    c.anti_windup = a == "freeze" ? AntiWindup::kFreeze : AntiWindup::kNone;
  }
  if (auto d = n["dual_layer"]) read_dual_layer(r, d, c.dual_layer);
  if (auto b = n["barrier"]) read_barrier(r, b, c.barrier);
  if (auto v = n["switching_form"]) {
    const std::string f = r.key_word(v, path + ".switching_form");
    c.switching_form = f == "integral" ? SwitchingForm::kIntegral : SwitchingForm::kLiteral;
  }
  if (auto f = n["command_filter"]) {
    const std::string fp = path + ".command_filter";
    r.check_section(f, fp);
    if (auto v = f["omega_n"]) c.command_filter.omega_n = r.key_number(v, fp + ".omega_n");
    if (auto v = f["zeta"]) c.command_filter.zeta = r.key_number(v, fp + ".zeta");
  }
  floor_given = false;
  if (auto v = n["thrust_floor"]; v && !v.IsNull()) {
    c.thrust_floor = r.key_number(v, path + ".thrust_floor");
    floor_given = true;
  }
  c.max_tilt = 0.0;
  if (auto v = n["max_tilt"]; v && !v.IsNull()) {
    c.max_tilt = r.key_number(v, path + ".max_tilt");
  }
}

void read_model(const Reader& r, const YAML::Node& n, Scenario& sc) {
  // docs/controller.md#sliding-surface: absent keys take the vehicle's values; rot_drag follows the
  // model's own drag when only drag is given (docs/model.md#equations-of-motion's rule applied
  // within the block).
  VehicleParams& m = sc.controller.model;
  m = sc.vehicle;
  if (!n) return;
  r.check_section(n, "controller.model");
  bool drag_given = false;
  const bool rot_given = read_vehicle_params(r, n, "controller.model", m, drag_given);
  if (drag_given && !rot_given) m.rot_drag = m.drag;
}

/// Deep merge: maps merge key by key, everything else replaces (docs/scenario-reference.md).
YAML::Node merged(const YAML::Node& base, const YAML::Node& over) {
  if (!base.IsMap() || !over.IsMap()) return YAML::Clone(over);
  YAML::Node out(YAML::NodeType::Map);
  for (const auto& kv : base) out[kv.first.Scalar()] = YAML::Clone(kv.second);
  for (const auto& kv : over) {
    const std::string key = kv.first.Scalar();
    const YAML::Node b = base[key];
    out[key] = b ? merged(b, kv.second) : YAML::Clone(kv.second);
  }
  return out;
}

/// YAML 1.2 forbids a repeated key; yaml-cpp keeps both and reads the first, so a silently
/// ignored value would result. It is an error instead.
void check_duplicates(const YAML::Node& n, const std::string& path, const std::string& source,
                      std::size_t& budget, int depth = 0) {
  // A scenario has a few hundred nodes; YAML aliases can expand a small file exponentially
  // ("billion laughs"), so the walk is capped. An anchor may even hold an alias of itself
  // (`a: &a [*a]`, a cycle) and yaml-cpp nests up to 2000 levels: the depth is capped too,
  // before the recursion overflows the stack (found by fuzzing, docs/fuzzing.md).
  if (budget == 0) {
    throw InputError(source, path, "too many YAML nodes (more than 100000; nested aliases?)");
  }
  if (depth > 64) {
    throw InputError(source, path, "nested more than 64 levels deep (a recursive alias?)");
  }
  --budget;
  if (n.IsMap()) {
    std::vector<std::string> seen;
    for (const auto& kv : n) {
      const std::string key = kv.first.Scalar();
      const std::string full = path.empty() ? key : path + "." + key;
      for (const std::string& s : seen) {
        if (s == key) {
          throw InputError(source, full,
                           fmt::format("duplicate key (line {})", kv.first.Mark().line + 1));
        }
      }
      seen.push_back(key);
      check_duplicates(kv.second, full, source, budget, depth + 1);
    }
  } else if (n.IsSequence()) {
    for (std::size_t i = 0; i < n.size(); ++i) {
      check_duplicates(n[i], fmt::format("{}[{}]", path, i), source, budget, depth + 1);
    }
  }
}

/// Counts the YAML documents of `text` without building them. yaml-cpp 0.7 never consumes a
/// ',' at the document level (", " or "- a\n,"): LoadAll then returns empty documents at that
/// place forever, allocating until memory runs out (found by fuzzing, docs/fuzzing.md). A
/// document starting where the previous one did is reported as a parser error instead.
std::size_t count_documents(const std::string& text) {
  struct Counter : YAML::EventHandler {
    std::size_t docs = 0;
    std::optional<YAML::Mark> stuck, last;
    void OnDocumentStart(const YAML::Mark& m) override {
      if (last && last->pos == m.pos) stuck = m;
      last = m;
      ++docs;
    }
    void OnDocumentEnd() override {}
    void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
    void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
    void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t,
                  const std::string&) override {}
    void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                         YAML::EmitterStyle::value) override {}
    void OnSequenceEnd() override {}
    void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                    YAML::EmitterStyle::value) override {}
    void OnMapEnd() override {}
  } counter;
  std::istringstream in(text);
  YAML::Parser parser(in);
  while (parser.HandleNextDocument(counter)) {
    if (counter.stuck) {
      const auto pos = static_cast<std::size_t>(std::max(counter.stuck->pos, 0));
      throw YAML::ParserException(
          *counter.stuck,
          fmt::format("unexpected '{}'", printable(pos < text.size() ? text.substr(pos, 1) : "")));
    }
  }
  return counter.docs;
}

YAML::Node load_yaml(const std::string& text, const std::string& source) {
  YAML::Node n;
  try {
    const std::size_t docs = count_documents(text);
    if (docs > 1) {
      throw InputError(source, "", fmt::format("holds {} YAML documents; a scenario is one", docs));
    }
    n = docs == 0 ? YAML::Node() : YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw InputError(source, "",
                     fmt::format("malformed YAML at line {}, column {}: {}", e.mark.line + 1,
                                 e.mark.column + 1, e.msg));
  }
  std::size_t budget = 100000;
  check_duplicates(n, "", source, budget);
  return n;
}

/// Whether `--set KEY=…` may address `key`: a key or section of the schema, with list
/// indices (`faults[0].scale`), or a whole element of a list of maps (`faults[0]`).
bool settable(const std::string& key) {
  if (find_key(key) != nullptr) return true;
  if (key.empty() || key.back() != ']') return false;
  const std::size_t br = key.rfind('[');
  if (br == std::string::npos || br + 2 >= key.size() ||
      key.substr(br + 1, key.size() - br - 2).find_first_not_of("0123456789") !=
          std::string::npos) {
    return false;
  }
  const KeyInfo* list = find_key(key.substr(0, br));
  return list != nullptr && list->type == KeyType::kList;
}

/// `a.b[i].c.d` as the path of the list (a, b), the index and the rest (c, d).
struct ListElement {
  std::vector<std::string> list_path, rest;
  std::size_t index = 0;
  std::string list_key;  // "a.b"
};

ListElement list_element(const std::vector<std::string>& parts) {
  ListElement le;
  bool found = false;
  for (const std::string& p : parts) {
    const std::size_t br = p.find('[');
    if (found) {
      le.rest.push_back(p);
    } else if (br != std::string::npos) {
      le.list_path.push_back(p.substr(0, br));
      // settable() checked the digits; a huge index is caught as out of range below.
      const std::string digits = p.substr(br + 1, p.size() - br - 2);
      le.index = digits.size() > 6 ? std::size_t{1000000} : std::stoul(digits);
      found = true;
    } else {
      le.list_path.push_back(p);
    }
  }
  for (const std::string& p : le.list_path) le.list_key += (le.list_key.empty() ? "" : ".") + p;
  return le;
}

/// The list at `le.list_path` of `root` (of the defaults when `root` does not give it),
/// with element `le.index` set to `value` at `le.rest`. The index may be the list's length:
/// the element is appended.
YAML::Node with_element(const YAML::Node& root, const ListElement& le, const YAML::Node& value,
                        const std::string& source, const std::string& key) {
  // The node at le.list_path, or nothing (an undefined node) when a map on the way lacks it.
  auto walk = [&](const YAML::Node& start, YAML::Node& out) {
    YAML::Node n = start;
    for (const std::string& p : le.list_path) {
      const YAML::Node& c = n;
      if (!c.IsMap() || !c[p]) return false;
      n.reset(c[p]);
    }
    out.reset(n);
    return true;
  };
  YAML::Node list;
  if (!walk(YAML::Clone(root), list)) {
    walk(YAML::Load(to_yaml(Scenario{})), list);  // the default list
  }
  if (!list || list.IsNull()) list = YAML::Node(YAML::NodeType::Sequence);
  if (!list.IsSequence()) {
    throw InputError(source, le.list_key,
                     fmt::format("expected a list, got {}", describe_node(list)));
  }
  if (le.index > list.size()) {
    throw InputError(
        source, key,
        fmt::format("index {} is out of range: '{}' has {} element{} (the next "
                    "index, {}, appends one)",
                    le.index, le.list_key, list.size(), list.size() == 1 ? "" : "s", list.size()));
  }
  YAML::Node tree = value;
  for (auto it = le.rest.rbegin(); it != le.rest.rend(); ++it) {
    YAML::Node m(YAML::NodeType::Map);
    m[*it] = tree;
    tree.reset(m);
  }
  YAML::Node out(YAML::NodeType::Sequence);
  for (std::size_t i = 0; i < list.size(); ++i) {
    if (i != le.index) {
      out.push_back(YAML::Clone(list[i]));
    } else {  // a whole element replaces it; a field merges into it
      out.push_back(le.rest.empty() ? YAML::Clone(tree) : merged(list[i], tree));
    }
  }
  if (le.index == list.size()) out.push_back(YAML::Clone(tree));
  return out;
}

}  // namespace

Scenario parse_scenario(const std::string& yaml_text, const std::string& source,
                        const std::vector<std::string>& overrides) {
  YAML::Node root = load_yaml(yaml_text, source);
  if (root.IsNull() || !root.IsDefined()) root = YAML::Node(YAML::NodeType::Map);
  if (!root.IsMap()) {
    throw InputError(source, "",
                     fmt::format("a scenario must be a YAML map, got {}", describe_node(root)));
  }
  std::vector<std::pair<std::string, std::string>> set_keys;
  for (const std::string& o : overrides) {
    const auto eq = o.find('=');
    if (eq == std::string::npos || eq == 0) {
      throw InputError("--set " + o, "", "expected KEY=VALUE, e.g. controller.mu=0.05");
    }
    const std::string key = o.substr(0, eq);
    const std::string value = o.substr(eq + 1);
    YAML::Node v;
    try {
      if (count_documents(value) > 1) {
        throw InputError("--set " + o, key, "value holds more than one YAML document");
      }
      v = YAML::Load(value);
    } catch (const YAML::ParserException& e) {
      throw InputError("--set " + o, key, fmt::format("value is not valid YAML: {}", e.msg));
    }
    // Build {a: {b: {c: v}}} and merge it in.
    YAML::Node tree = v;
    std::string_view rest = key;
    std::vector<std::string> parts;
    while (true) {
      const auto dot = rest.find('.');
      parts.emplace_back(rest.substr(0, dot));
      if (parts.back().empty()) throw InputError("--set " + o, key, "empty key segment");
      if (dot == std::string_view::npos) break;
      rest = rest.substr(dot + 1);
    }
    // docs/scenario-reference.md: unknown keys are an error; a --set path must be a key (or
    // section) of the schema, an element of a list of maps by index (`faults[0].effectiveness`,
    // `faults[1]`).
    if (!settable(key)) {
      const std::string near = nearest_key(key);
      throw InputError(fmt::format("{} ({})", source, o.starts_with("--") ? o : "--set " + o), key,
                       near.empty()
                           ? std::string("unknown key (quadtwist show --keys lists every key)")
                           : fmt::format("unknown key (did you mean '{}'?)", near));
    }
    // The same caps as for a file (duplicate keys, node count, depth) before merging.
    std::size_t budget = 100000;
    check_duplicates(v, key, "--set " + o, budget,
                     static_cast<int>(std::min<std::size_t>(parts.size(), 100)));
    if (key.find('[') != std::string::npos) {
      // An element of a list: the whole list, with that element changed, replaces the list.
      ListElement le = list_element(parts);
      tree = with_element(root, le, tree, "--set " + o, key);
      parts = le.list_path;
    }
    for (auto it = parts.rbegin(); it != parts.rend(); ++it) {
      YAML::Node m(YAML::NodeType::Map);
      m[*it] = tree;
      tree.reset(m);  // rebind (operator= would overwrite the node that `v` shares)
    }
    // docs/scenario-reference.md: a new reference (or yaw) type starts from that type's defaults —
    // also when the new type comes from --set over a file that spells out the old type's keys. The
    // type comes as `reference.type=T`, or inside a map: `reference={type: T, ...}`.
    const YAML::Node& cv = v;
    std::string new_type;
    bool yaw = false, type_change = false;
    if ((key == "reference.type" || key == "reference.yaw.type") && cv.IsScalar()) {
      yaw = key == "reference.yaw.type";
      new_type = cv.Scalar();
      type_change = true;
    } else if ((key == "reference" || key == "reference.yaw") && cv.IsMap() && cv["type"] &&
               cv["type"].IsScalar()) {
      yaw = key == "reference.yaw";
      new_type = cv["type"].Scalar();
      type_change = true;
    }
    if (type_change) {
      const YAML::Node& croot = root;
      const YAML::Node ref = croot["reference"];
      const YAML::Node blk = yaw ? (ref && ref.IsMap() ? ref["yaw"] : YAML::Node()) : ref;
      if (blk && blk.IsMap()) {
        const YAML::Node old_type = blk["type"];
        const std::string old =
            old_type && old_type.IsScalar() ? old_type.Scalar() : (yaw ? "constant" : "helix");
        if (old != new_type) {
          YAML::Node fresh(YAML::NodeType::Map);
          if (!yaw && blk["yaw"]) fresh["yaw"] = YAML::Clone(blk["yaw"]);
          YAML::Node new_ref = YAML::Clone(ref);
          if (yaw) {
            new_ref["yaw"] = fresh;
          } else {
            new_ref = fresh;
          }
          YAML::Node new_root = YAML::Clone(root);
          new_root["reference"] = new_ref;
          root = new_root;
        }
      }
    }
    root = merged(root, tree);
    set_keys.emplace_back(key, o);
  }

  const Reader r(source, set_keys);
  Scenario sc;
  r.check_section(root, "");
  if (auto v = root["name"]) sc.name = r.string(v, "name");
  if (auto v = root["description"]) sc.description = r.string(v, "description");
  if (auto v = root["duration"]) sc.duration = r.key_number(v, "duration");
  if (auto v = root["sample_time"]) sc.sample_time = r.key_number(v, "sample_time");
  if (sc.duration / sc.sample_time > 1e10) {
    r.fail_related("duration", {"duration", "sample_time"},
                   fmt::format("{} / {} is more than 1e10 samples", sc.duration, sc.sample_time));
  }
  if (sc.samples() < 1) {
    r.fail_related("duration", {"duration", "sample_time"},
                   fmt::format("gives no sample: round({} / {}) = 0", sc.duration, sc.sample_time));
  }
  if (auto v = root["substeps"]) sc.substeps = r.key_int(v, "substeps");
  if (static_cast<double>(sc.samples()) * static_cast<double>(sc.substeps) > 1e10) {
    r.fail_related("substeps", {"substeps", "duration", "sample_time"},
                   fmt::format("{} samples × {} substeps is more than 1e10 RK4 steps", sc.samples(),
                               sc.substeps));
  }
  if (auto v = root["vehicle"]) read_vehicle(r, v, sc);
  if (auto v = root["initial_state"]) read_initial_state(r, v, sc);
  if (auto v = root["reference"]) read_reference(r, v, sc);
  if (auto v = root["disturbance"]) read_disturbance(r, v, sc);
  bool floor_given = false;
  YAML::Node ctrl = root["controller"];
  if (ctrl) {
    read_controller(r, ctrl, sc, floor_given);
    read_model(r, ctrl["model"], sc);
    validate_laws(r, sc.controller);
  } else {
    sc.controller.model = sc.vehicle;
  }
  if (!floor_given) {
    // docs/controller.md#attitude-command: default floor 0.1·m·g of the nominal model.
    sc.controller.thrust_floor = 0.1 * sc.controller.model.mass * sc.controller.model.gravity;
    if (!(sc.controller.thrust_floor > 0.0)) {
      r.fail_related("controller.thrust_floor",
                     {"controller.thrust_floor", "vehicle.gravity", "controller.model.gravity"},
                     "the default 0.1·m·g is 0 because gravity is 0: set a positive thrust_floor");
    }
  }
  if (auto m = root["metrics"]) {
    r.check_section(m, "metrics");
    if (auto v = m["hf_cutoff"]) sc.metrics.hf_cutoff = r.key_number(v, "metrics.hf_cutoff");
    if (auto v = m["steady_after"]) {
      sc.metrics.steady_after = r.key_number(v, "metrics.steady_after");
    }
    if (auto v = m["settle_band"]) {
      sc.metrics.settle_band = r.key_number(v, "metrics.settle_band");
    }
  }
  if (auto o = root["output"]) {
    r.check_section(o, "output");
    if (auto v = o["decimation"]) sc.decimation = r.key_int(v, "output.decimation");
  }
  // The realistic world (docs/realistic-world.md#wind, docs/realistic-world.md#rotors-and-motors,
  // docs/realistic-world.md#sensors, docs/realistic-world.md#random-numbers).
  if (auto v = root["seed"]) read_seed(r, v, sc);
  if (auto v = root["wind"]) read_wind(r, v, sc);
  if (auto v = root["actuators"]) read_actuators(r, v, sc);
  if (auto v = root["sensors"]) read_sensors(r, v, sc);
  if (auto v = root["faults"]) read_faults(r, v, sc);
  validate_layers(r, sc);
  return sc;
}

LoadedScenario load_scenario(const std::string& spec, const std::vector<std::string>& overrides) {
  LoadedScenario out;
  std::string text;
  if (spec == "-") {
    out.source = "<stdin>";
    std::ostringstream ss;
    ss << std::cin.rdbuf();
    text = ss.str();
    out.name = "stdin";
  } else if (auto preset = find_preset(spec)) {
    out.source = fmt::format("preset {}", spec);
    text = std::string(preset->yaml);
    out.name = spec;
  } else {
    const std::filesystem::path p(spec);
    std::error_code ec;
    if (!std::filesystem::exists(p, ec)) {
      std::string names;
      for (const Preset& pr : presets())
        names += (names.empty() ? "" : ", ") + std::string(pr.name);
      throw InputError(spec, "", fmt::format("no such file, and not a preset ({})", names));
    }
    if (std::filesystem::is_directory(p, ec))
      throw InputError(spec, "", "is a directory, not a scenario file");
    std::ifstream in(p, std::ios::binary);
    if (!in) throw InputError(spec, "", "cannot be read");
    std::ostringstream ss;
    ss << in.rdbuf();
    text = ss.str();
    out.source = spec;
    out.name = p.stem().string();
  }
  out.scenario = parse_scenario(text, out.source, overrides);
  if (!out.scenario.name.empty()) out.name = out.scenario.name;
  out.scenario.name = out.name;
  return out;
}

// Printing --------------------------------------------------------------------------------

namespace {

std::string num(double v) { return fmt::format("{}", v); }

template <int N>
std::string list(const Eigen::Matrix<double, N, 1>& v) {
  std::string s = "[";
  for (int i = 0; i < N; ++i) s += (i ? ", " : "") + num(v[i]);
  return s + "]";
}

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char ch : s) {
    if (ch == '"' || ch == '\\') out += '\\';
    if (ch == '\n') {
      out += "\\n";
      continue;
    }
    out += ch;
  }
  return out + "\"";
}

std::string vehicle_block(const VehicleParams& v) {
  return fmt::format("mass: {}, drag: {}, rot_drag: {}, inertia: {}, gravity: {}", num(v.mass),
                     num(v.drag), num(v.rot_drag), list<3>(v.inertia), num(v.gravity));
}

}  // namespace

std::string to_yaml(const Scenario& sc) {
  std::string y;
  auto line = [&y](const std::string& s) { y += s + "\n"; };
  if (!sc.name.empty()) line("name: " + quoted(sc.name));
  if (!sc.description.empty()) line("description: " + quoted(sc.description));
  line("duration: " + num(sc.duration));
  line("sample_time: " + num(sc.sample_time));
  line(fmt::format("substeps: {}", sc.substeps));
  line(fmt::format("vehicle: {{{}, coupling: {}}}", vehicle_block(sc.vehicle),
                   sc.coupling == Coupling::kAttitude ? "attitude" : "none"));
  const InitialState& is = sc.initial_state;
  line(fmt::format("initial_state: {{position: {}, velocity: {}, attitude: {}, rates: {}}}",
                   list<3>(is.position), list<3>(is.velocity), list<3>(is.attitude),
                   list<3>(is.rates)));
  const ReferenceParams& r = sc.reference;
  line("reference:");
  switch (r.type) {
    case ReferenceType::kHelix:
      line("  type: helix");
      line("  center: " + list<2>(r.center));
      line("  radius: " + num(r.radius));
      line("  omega: " + num(r.omega));
      line("  z0: " + num(r.z0));
      line("  climb_rate: " + num(r.climb_rate));
      break;
    case ReferenceType::kLemniscate:
      line("  type: lemniscate");
      line("  center: " + list<2>(r.center));
      line("  amplitude: " + num(r.amplitude));
      line("  omega: " + num(r.omega));
      line("  z0: " + num(r.z0));
      break;
    case ReferenceType::kSetpoint:
      line("  type: setpoint");
      line("  position: " + list<3>(r.position));
      break;
  }
  if (r.yaw.type == YawType::kConstant) {
    line(fmt::format("  yaw: {{type: constant, value: {}}}", num(r.yaw.value)));
  } else {
    line(fmt::format("  yaw: {{type: sine, offset: {}, amplitude: {}, omega: {}}}",
                     num(r.yaw.offset), num(r.yaw.amplitude), num(r.yaw.omega)));
  }
  if (sc.disturbance.empty()) {
    line("disturbance: []");
  } else {
    line("disturbance:");
    for (const DisturbanceTerm& t : sc.disturbance) {
      if (t.type == DisturbanceType::kSine) {
        line(fmt::format("  - {{type: sine, amplitude: {}, omega: {}, phase: {}, offset: {}}}",
                         list<6>(t.amplitude), list<6>(t.omega), list<6>(t.phase),
                         list<6>(t.offset)));
      } else {
        std::string off;
        if (t.t_off.allFinite()) {
          off = ", t_off: " + list<6>(t.t_off);
        } else if (t.t_off.array().isFinite().any()) {
          off = ", t_off: [";
          for (int a = 0; a < 6; ++a) {
            off += (a ? ", " : "") +
                   (std::isfinite(t.t_off[a]) ? num(t.t_off[a]) : std::string("null"));
          }
          off += "]";
        }
        line(fmt::format("  - {{type: step, offset: {}, t_on: {}{}}}", list<6>(t.offset),
                         list<6>(t.t_on), off));
      }
    }
  }
  const ControllerParams& c = sc.controller;
  line("controller:");
  line(fmt::format("  type: {}", to_string(c.type)));
  line(fmt::format("  model: {{{}}}", vehicle_block(c.model)));
  // Every key is written, also those of the other controller types (docs/scenario-reference.md
  // keeps them), so
  // `--controller OTHER` on this file runs with the same gains as on the original.
  line("  # sliding-mode family (astsmc, stsmc, smc): surface, eqs. (8)-(9)");
  line("  alpha1: " + num(c.alpha1));
  line("  beta1: " + list<6>(c.beta1));
  line("  beta2: " + list<6>(c.beta2));
  line("  beta3: " + list<6>(c.beta3));
  line("  # astsmc (docs/controller.md)");
  line("  omega1: " + list<6>(c.omega1));
  line("  gamma1: " + list<6>(c.gamma1));
  line("  chi: " + list<6>(c.chi));
  line("  epsilon: " + list<6>(c.epsilon));
  line("  lambda1_init: " + list<6>(c.lambda1_init));
  line("  mu: " + list<6>(c.mu));
  line(fmt::format("  adaptation: {}", to_string(c.adaptation)));
  line("  lambda1_min: " + list<6>(c.lambda1_min));
  line("  eta: " + list<6>(c.eta));
  line(fmt::format("  switching_form: {}",
                   c.switching_form == SwitchingForm::kIntegral ? "integral" : "literal"));
  line("  dual_layer:  # adaptation: dual_layer (docs/controller.md#dual-layer)");
  line("    a0: " + list<6>(c.dual_layer.a0));
  line("    l_init: " + list<6>(c.dual_layer.l_init));
  line("    alpha: " + num(c.dual_layer.alpha));
  line("    margin: " + list<6>(c.dual_layer.margin));
  line("    tau: " + num(c.dual_layer.tau));
  line("    r0: " + list<6>(c.dual_layer.r0));
  line("    gamma: " + list<6>(c.dual_layer.gamma));
  line("    l_min: " + list<6>(c.dual_layer.l_min));
  line("    l_max: " + list<6>(c.dual_layer.l_max));
  line("    r_max: " + list<6>(c.dual_layer.r_max));
  line("  barrier:  # adaptation: barrier (docs/controller.md#barrier)");
  line("    a0: " + list<6>(c.barrier.a0));
  line("    l_init: " + list<6>(c.barrier.l_init));
  line("    width: " + list<6>(c.barrier.width));
  line("    l_floor: " + list<6>(c.barrier.l_floor));
  line("    k_reach: " + list<6>(c.barrier.k_reach));
  line("    l_max: " + list<6>(c.barrier.l_max));
  line("  # stsmc (docs/controller.md)");
  line("  lambda1: " + list<6>(c.lambda1));
  line("  lambda2: " + list<6>(c.lambda2));
  line("  # smc (docs/controller.md)");
  line("  k: " + list<6>(c.k));
  line("  boundary_layer: " + list<6>(c.boundary_layer));
  line("  # pid (docs/controller.md)");
  line("  kp: " + list<6>(c.kp));
  line("  ki: " + list<6>(c.ki));
  line("  kd: " + list<6>(c.kd));
  line("  # attitude-command path (docs/controller.md), all controllers");
  line(fmt::format("  command_filter: {{omega_n: {}, zeta: {}}}", num(c.command_filter.omega_n),
                   num(c.command_filter.zeta)));
  line("  thrust_floor: " + num(c.thrust_floor));
  line(c.max_tilt > 0.0 ? "  max_tilt: " + num(c.max_tilt) : "  max_tilt: null  # none");
  line(fmt::format("  anti_windup: {}  # all controllers (docs/controller.md#anti-windup)",
                   c.anti_windup == AntiWindup::kFreeze ? "freeze" : "none"));
  line(fmt::format("metrics: {{steady_after: {}, settle_band: {}, hf_cutoff: {}}}",
                   num(sc.metrics.steady_after), num(sc.metrics.settle_band),
                   num(sc.metrics.hf_cutoff)));
  line(fmt::format("output: {{decimation: {}}}", sc.decimation));
  y += layers_yaml(sc);
  y += faults_yaml(sc);
  return y;
}

}  // namespace quadtwist
