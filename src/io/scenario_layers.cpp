#include "scenario_layers.hpp"

#include <charconv>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "scenario_sections.hpp"

namespace quadtwist::detail {

namespace {

/// The enum value of one word of the schema's enum key `key` (YAML text → enum value); an
/// unknown word fails naming the schema's words.
template <class E>
E read_enum(const Reader& r, const YAML::Node& n, const std::string& key,
            std::initializer_list<std::pair<const char*, E>> values) {
  const std::string w = r.key_word(n, key);
  for (const auto& [name, value] : values) {
    if (w == name) return value;
  }
  throw std::logic_error(fmt::format("{}: the schema's word '{}' has no value", key, w));
}

}  // namespace

void read_seed(const Reader& r, const YAML::Node& n, Scenario& sc) {
  // docs/realistic-world.md#random-numbers: an unsigned 64-bit integer. Digits only: no sign, no
  // fraction, no exponent.
  if (!n.IsScalar()) {
    r.fail("seed", fmt::format("expected a non-negative integer, got {}", describe_node(n)));
  }
  const std::string& s = n.Scalar();
  std::uint64_t v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || s[0] == '+' || s[0] == '-' || ec == std::errc::invalid_argument ||
      end != s.data() + s.size()) {
    r.fail("seed", fmt::format("must be a non-negative integer, got {}", describe_node(n)));
  }
  if (ec == std::errc::result_out_of_range) {
    r.fail("seed", fmt::format("must be at most 2^64 - 1, got {}", describe_node(n)));
  }
  sc.seed = v;
}

void read_wind(const Reader& r, const YAML::Node& n, Scenario& sc) {
  r.check_section(n, "wind");
  WindParams& w = sc.wind;
  if (auto v = n["mean"]) w.mean = r.key_vec<3>(v, "wind.mean");
  if (auto p = n["profile"]) {
    // docs/realistic-world.md#wind-profile: {times: [t0 < t1 < …], values: [[wx, wy, wz], …]}.
    w.profile_times.clear();
    w.profile_values.clear();
    if (!p.IsNull()) {
      r.check_section(p, "wind.profile");
      const YAML::Node ts = p["times"], vs = p["values"];
      if (!ts || !ts.IsSequence() || ts.size() == 0) {
        r.fail("wind.profile.times", fmt::format("expected a non-empty list of times [s], got {}",
                                                 ts ? describe_node(ts) : std::string("nothing")));
      }
      if (!vs || !vs.IsSequence() || vs.size() != ts.size()) {
        r.fail("wind.profile.values",
               fmt::format("expected one [wx, wy, wz] per time ({} of them), got {}", ts.size(),
                           vs ? describe_node(vs) : std::string("nothing")));
      }
      for (std::size_t i = 0; i < ts.size(); ++i) {
        const std::string key = fmt::format("wind.profile.times[{}]", i);
        const double t = r.number(ts[i], key);
        if (i > 0 && !(t > w.profile_times.back())) {
          r.fail(key, fmt::format("the times must increase strictly, got {} after {}", t,
                                  w.profile_times.back()));
        }
        w.profile_times.push_back(t);
        w.profile_values.push_back(
            r.vec<3>(vs[i], fmt::format("wind.profile.values[{}]", i), false, "wx, wy, wz in m/s"));
      }
    }
  }
  if (auto g = n["gusts"]) {
    w.gusts.clear();  // docs/scenario-reference.md: lists replace
    if (!g.IsNull()) {
      if (!g.IsSequence()) {
        r.fail("wind.gusts", fmt::format("expected a list of gusts, got {}", describe_node(g)));
      }
      for (std::size_t i = 0; i < g.size(); ++i) {
        const std::string path = fmt::format("wind.gusts[{}]", i);
        const YAML::Node e = g[i];
        r.check_section(e, path);
        GustParams gp;
        if (auto v = e["t_start"]) gp.t_start = r.key_number(v, path + ".t_start");
        if (auto v = e["rise"]) gp.rise = r.key_number(v, path + ".rise");
        if (auto v = e["hold"]) gp.hold = r.key_number(v, path + ".hold");
        if (auto v = e["fall"]) gp.fall = r.key_number(v, path + ".fall");
        if (auto v = e["amplitude"]) gp.amplitude = r.key_vec<3>(v, path + ".amplitude");
        w.gusts.push_back(gp);
      }
    }
  }
  if (auto t = n["turbulence"]) {
    const std::string path = "wind.turbulence";
    r.check_section(t, path);
    TurbulenceParams& tp = w.turbulence;
    if (auto v = t["model"]) {
      tp.model = read_enum<TurbulenceModel>(
          r, v, path + ".model",
          {{"none", TurbulenceModel::kNone}, {"dryden", TurbulenceModel::kDryden}});
    }
    if (auto v = t["w20"]) tp.w20 = r.key_number(v, path + ".w20");
    if (auto v = t["altitude"]) tp.altitude = r.key_number(v, path + ".altitude");
    if (auto v = t["airspeed"]) {
      tp.airspeed.reset();
      if (!v.IsNull()) tp.airspeed = r.key_number(v, path + ".airspeed");
    }
    if (auto v = t["heading"]) {
      tp.heading.reset();
      if (!v.IsNull()) tp.heading = r.key_number(v, path + ".heading");
    }
  }
}

void read_actuators(const Reader& r, const YAML::Node& n, Scenario& sc) {
  const std::string path = "actuators";
  r.check_section(n, path);
  ActuatorParams& a = sc.actuators;
  if (auto v = n["model"]) {
    a.model = read_enum<ActuatorModel>(
        r, v, path + ".model",
        {{"ideal", ActuatorModel::kIdeal}, {"rotors", ActuatorModel::kRotors}});
  }
  if (auto v = n["layout"]) {
    a.layout = read_enum<RotorLayout>(r, v, path + ".layout",
                                      {{"x", RotorLayout::kX}, {"plus", RotorLayout::kPlus}});
  }
  if (auto v = n["allocation"]) {
    a.allocation = read_enum<AllocationMethod>(r, v, path + ".allocation",
                                               {{"clip", AllocationMethod::kClip},
                                                {"px4", AllocationMethod::kPx4},
                                                {"crazyflie", AllocationMethod::kCrazyflie}});
  }
  if (auto v = n["arm"]) a.arm = r.key_number(v, path + ".arm");
  if (auto v = n["thrust_coefficient"]) {
    a.thrust_coefficient = r.key_number(v, path + ".thrust_coefficient");
  }
  if (auto v = n["yaw_coefficient"]) a.yaw_coefficient = r.key_number(v, path + ".yaw_coefficient");
  if (auto v = n["speed_min"]) a.speed_min = r.key_number(v, path + ".speed_min");
  if (auto v = n["speed_max"]) a.speed_max = r.key_number(v, path + ".speed_max");
  if (auto v = n["time_constant"]) a.time_constant = r.key_number(v, path + ".time_constant");
  if (!(a.speed_max > a.speed_min)) {
    r.fail_related(
        path + ".speed_max", {path + ".speed_max", path + ".speed_min"},
        fmt::format("must be greater than speed_min ({} <= {})", a.speed_max, a.speed_min));
  }
}

void read_sensors(const Reader& r, const YAML::Node& n, Scenario& sc) {
  const std::string path = "sensors";
  r.check_section(n, path);
  SensorParams& s = sc.sensors;
  if (auto v = n["model"]) {
    s.model = read_enum<SensorModel>(
        r, v, path + ".model", {{"ideal", SensorModel::kIdeal}, {"noisy", SensorModel::kNoisy}});
  }
  struct Ch {
    const char* name;
    SensorChannel* c;
  };
  for (const Ch& ch : {Ch{"position", &s.position}, Ch{"velocity", &s.velocity},
                       Ch{"attitude", &s.attitude}, Ch{"rates", &s.rates}}) {
    const YAML::Node c = n[ch.name];
    if (!c) continue;
    const std::string cp = Reader::sub(path, ch.name);
    r.check_section(c, cp);
    if (auto v = c["std"]) ch.c->std = r.key_number(v, cp + ".std");
    if (auto v = c["bias"]) ch.c->bias = r.key_number(v, cp + ".bias");
    if (auto v = c["rate"]) ch.c->rate = r.key_number(v, cp + ".rate");
    if (auto v = c["delay"]) ch.c->delay = r.key_number(v, cp + ".delay");
  }
}

void validate_layers(const Reader& r, const Scenario& sc) {
  if (sc.actuators.model == ActuatorModel::kRotors &&
      sc.actuators.allocation == AllocationMethod::kCrazyflie &&
      sc.actuators.layout != RotorLayout::kX) {
    r.fail_related("actuators.allocation", {"actuators.allocation", "actuators.layout"},
                   "crazyflie is the firmware's X-layout power distribution: it needs "
                   "actuators.layout: x");
  }
  if (sc.plant.model != PlantModel::kPaper && sc.coupling == Coupling::kNone) {
    r.fail_related("vehicle.coupling", {"vehicle.coupling", "plant.model"},
                   fmt::format("none is eq. (1)'s reading of the paper's plant only; plant.model: "
                               "{} projects the thrust with its attitude (use coupling: attitude)",
                               name(sc.plant.model)));
  }
  if (sc.actuators.model == ActuatorModel::kRotors && sc.coupling == Coupling::kNone) {
    r.fail_related("actuators.model", {"actuators.model", "vehicle.coupling"},
                   "rotors need vehicle.coupling: attitude (with coupling: none the plant takes "
                   "the position controller's force, which no rotor can deliver)");
  }
  // docs/realistic-world.md#sensors: n_s = 1/(rate·Ts) an integer ≥ 1, n_d = delay/Ts an integer ≥
  // 0. Checked only with model: noisy (the ideal sensors ignore them, so any sample_time stays
  // valid).
  if (sc.sensors.model != SensorModel::kNoisy) return;
  const double ts = sc.sample_time;
  struct Ch {
    const char* name;
    const SensorChannel* c;
  };
  for (const Ch& ch : {Ch{"position", &sc.sensors.position}, Ch{"velocity", &sc.sensors.velocity},
                       Ch{"attitude", &sc.sensors.attitude}, Ch{"rates", &sc.sensors.rates}}) {
    const std::string cp = fmt::format("sensors.{}", ch.name);
    if (!samples_per_period(ch.c->rate, ts)) {
      const double ns = 1.0 / (ch.c->rate * ts);
      r.fail_related(
          cp + ".rate", {cp + ".rate", "sample_time", "sensors.model"},
          fmt::format("{} Hz does not divide the sample rate 1/{} s = {} Hz (1/(rate·Ts) "
                      "= {:.6g} must be an integer >= 1)",
                      ch.c->rate, ts, 1.0 / ts, ns));
    }
    const double nd = ch.c->delay / ts;
    const double nd_round = std::round(nd);
    if (std::abs(nd - nd_round) > 1e-9 * std::max(1.0, nd_round) || nd_round > 1e9) {
      r.fail_related(
          cp + ".delay", {cp + ".delay", "sample_time", "sensors.model"},
          fmt::format("{} s is not a multiple of the sample time {} s", ch.c->delay, ts));
    }
  }
}

namespace {

YNode vec3(const Vec3& v) {
  YNode l = list(/*flow=*/true);
  for (int i = 0; i < 3; ++i) l.items.push_back(number(v[i]));
  return l;
}

YNode opt(const std::optional<double>& v) { return v ? number(*v) : plain("null"); }

}  // namespace

void add_layers(YNode& root, const Scenario& sc) {
  root.add("seed", plain(fmt::format("{}", sc.seed)));
  const WindParams& w = sc.wind;
  YNode wind = map(/*flow=*/false);
  wind.add("mean", vec3(w.mean));
  YNode gusts = list(/*flow=*/false);
  for (const GustParams& g : w.gusts) {
    YNode e = map(/*flow=*/true);
    e.add("t_start", number(g.t_start));
    e.add("rise", number(g.rise));
    e.add("hold", number(g.hold));
    e.add("fall", number(g.fall));
    e.add("amplitude", vec3(g.amplitude));
    gusts.items.push_back(std::move(e));
  }
  wind.add("gusts", std::move(gusts));
  // Only with a profile: every scenario without one resolves as it did.
  if (!w.profile_times.empty()) {
    YNode prof = map(/*flow=*/false);
    YNode times = list(/*flow=*/true);
    YNode values = list(/*flow=*/false);
    for (std::size_t i = 0; i < w.profile_times.size(); ++i) {
      times.items.push_back(number(w.profile_times[i]));
      values.items.push_back(vec3(w.profile_values[i]));
    }
    prof.add("times", std::move(times));
    prof.add("values", std::move(values));
    wind.add("profile", std::move(prof));
  }
  const TurbulenceParams& t = w.turbulence;
  YNode turb = map(/*flow=*/true);
  turb.add("model", plain(t.model == TurbulenceModel::kDryden ? "dryden" : "none"));
  turb.add("w20", number(t.w20));
  turb.add("altitude", number(t.altitude));
  turb.add("airspeed", opt(t.airspeed));
  turb.add("heading", opt(t.heading));
  wind.add("turbulence", std::move(turb));
  root.add("wind", std::move(wind));
  const ActuatorParams& a = sc.actuators;
  YNode act = map(/*flow=*/false);
  act.add("model", plain(a.model == ActuatorModel::kRotors ? "rotors" : "ideal"));
  act.add("layout", plain(a.layout == RotorLayout::kX ? "x" : "plus"));
  act.add("arm", number(a.arm));
  act.add("thrust_coefficient", number(a.thrust_coefficient));
  act.add("yaw_coefficient", number(a.yaw_coefficient));
  act.add("speed_min", number(a.speed_min));
  act.add("speed_max", number(a.speed_max));
  act.add("time_constant", number(a.time_constant));
  act.add("allocation", plain(a.allocation == AllocationMethod::kPx4         ? "px4"
                              : a.allocation == AllocationMethod::kCrazyflie ? "crazyflie"
                                                                             : "clip"));
  root.add("actuators", std::move(act));
  const SensorParams& s = sc.sensors;
  YNode sens = map(/*flow=*/false);
  sens.add("model", plain(s.model == SensorModel::kNoisy ? "noisy" : "ideal"));
  auto ch = [&](const char* name, const SensorChannel& c) {
    YNode m = map(/*flow=*/true);
    m.add("std", number(c.std));
    m.add("bias", number(c.bias));
    m.add("rate", number(c.rate));
    m.add("delay", number(c.delay));
    sens.add(name, std::move(m));
  };
  ch("position", s.position);
  ch("velocity", s.velocity);
  ch("attitude", s.attitude);
  ch("rates", s.rates);
  root.add("sensors", std::move(sens));
}

}  // namespace quadtwist::detail
