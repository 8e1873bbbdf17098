#include "quadtwist/io/results.hpp"

#include <fmt/compile.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <system_error>

#include "csv_row.hpp"
#include "quadtwist/io/scenario_io.hpp"
#include "quadtwist/requirements/evaluate.hpp"
#include "quadtwist/requirements/robustness_json.hpp"
#include "scenario_tree.hpp"

namespace quadtwist {

namespace fs = std::filesystem;
using nlohmann::json;

const std::vector<std::string>& timeseries_columns() {
  static const std::vector<std::string> kCols = [] {
    // e_p and tilt_deg (after psi_d) are the values requirements read
    // (docs/requirements.md#signals).
    std::vector<std::string> c = {"t",   "x",   "y",     "z",       "phi",    "theta", "psi",
                                  "vx",  "vy",  "vz",    "dphi",    "dtheta", "dpsi",  "x_d",
                                  "y_d", "z_d", "phi_d", "theta_d", "psi_d",  "e_p",   "tilt_deg",
                                  "u1",  "u2",  "u3",    "u4"};
    for (const char* prefix : {"s_", "lambda1_", "lambda2_"}) {
      for (std::string_view a : kAxisNames) c.push_back(prefix + std::string(a));
    }
    for (const char* extra : {"phi_cmd", "theta_cmd", "u_x", "u_y", "u_z"}) c.emplace_back(extra);
    return c;
  }();
  return kCols;
}

namespace {

json requirements_json(const std::vector<RequirementResult>& results) {
  json out = json::object();
  for (const RequirementResult& q : results) {
    out[q.name] = {{"formula", q.formula},
                   {"robustness", requirements::robustness_json<json>(q.robustness)},
                   {"holds", q.holds}};
  }
  return out;
}

}  // namespace

fs::path partial_name(const fs::path& path) {
  // Unique per process and call, so two runs into one directory never share a temporary.
  static std::atomic<unsigned> counter{0};
  return path.string() + fmt::format(".partial-{}-{}", ::getpid(), counter++);
}

std::vector<std::string> timeseries_columns(const LayerRow& layers) {
  std::vector<std::string> c = timeseries_columns();
  if (layers.wind_on) {
    for (const char* n : {"wind_x", "wind_y", "wind_z"}) c.emplace_back(n);
  }
  if (layers.rotors_on) {
    for (const char* n : {"f1", "f2", "f3", "f4"}) c.emplace_back(n);
    for (const char* suffix : {"_alloc", "_act"}) {
      for (const char* u : {"u1", "u2", "u3", "u4"}) c.push_back(std::string(u) + suffix);
    }
  }
  if (layers.sensors_on) {
    for (const char* n :
         {"x", "y", "z", "phi", "theta", "psi", "vx", "vy", "vz", "dphi", "dtheta", "dpsi"}) {
      c.push_back(std::string("y_") + n);
    }
  }
  return c;
}

void row_values(double t, const Vec12& x, const ControlOutput& c, const LayerRow& l,
                bool has_surface, bool has_gains, double* out) noexcept {
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  double* o = out;
  *o++ = t;
  for (int i = 0; i < 12; ++i) *o++ = x[i];
  for (int i = 0; i < 6; ++i) *o++ = c.desired[i];
  double derived[5];
  requirements::derived_signals(x, c, derived);
  *o++ = derived[3];  // e_p
  *o++ = derived[4];  // tilt_deg
  *o++ = c.input.u1;
  for (int i = 0; i < 3; ++i) *o++ = c.input.torque[i];
  for (int i = 0; i < 6; ++i) *o++ = has_surface ? c.s[i] : nan;
  for (int i = 0; i < 6; ++i) *o++ = has_gains ? c.lambda1[i] : nan;
  for (int i = 0; i < 6; ++i) *o++ = has_gains ? c.lambda2[i] : nan;
  *o++ = c.phi_raw;
  *o++ = c.theta_raw;
  for (int i = 0; i < 3; ++i) *o++ = c.input.force[i];
  if (l.wind_on) {
    for (int i = 0; i < 3; ++i) *o++ = l.wind[i];
  }
  if (l.rotors_on) {
    for (int i = 0; i < 4; ++i) *o++ = l.rotor_thrust[i];
    for (int i = 0; i < 4; ++i) *o++ = l.u_alloc[i];
    for (int i = 0; i < 4; ++i) *o++ = l.u_act[i];
  }
  if (l.sensors_on) {
    for (int i = 0; i < 12; ++i) *o++ = l.measured[i];
  }
}

std::vector<bool> blank_columns(const LayerRow& layers, bool has_surface, bool has_gains) {
  std::vector<bool> blank(timeseries_columns(layers).size(), false);
  // t, x (12), desired (6), e_p, tilt_deg, u1, torques (3), then s (6), lambda1 (6),
  // lambda2 (6).
  constexpr std::size_t kS = 25, kLambda = 31;
  for (std::size_t i = 0; i < 6; ++i) blank[kS + i] = !has_surface;
  for (std::size_t i = 0; i < 12; ++i) blank[kLambda + i] = !has_gains;
  return blank;
}

ColumnRecorder::ColumnRecorder(const LayerRow& layers, bool has_surface, bool has_gains)
    : layers_(layers), has_surface_(has_surface), has_gains_(has_gains) {
  series_.names = timeseries_columns(layers);
  series_.values.resize(series_.names.size());
  series_.blank = blank_columns(layers, has_surface, has_gains);
  row_.resize(series_.names.size());
}

void ColumnRecorder::reserve(std::size_t rows) {
  for (auto& c : series_.values) c.reserve(rows);
}

void ColumnRecorder::on_row(std::int64_t k, double t, const Vec12& x, const ControlOutput& c) {
  on_sample(k, t, x, c, layers_);
}

void ColumnRecorder::on_sample(std::int64_t /*k*/, double t, const Vec12& x, const ControlOutput& c,
                               const LayerRow& layers) {
  LayerRow l = layers;  // the groups are those this recorder was made for
  l.wind_on = layers_.wind_on;
  l.rotors_on = layers_.rotors_on;
  l.sensors_on = layers_.sensors_on;
  row_values(t, x, c, l, has_surface_, has_gains_, row_.data());
  for (std::size_t i = 0; i < row_.size(); ++i) series_.values[i].push_back(row_[i]);
}

CsvSink::CsvSink(const fs::path& path, bool has_surface, bool has_gains, const LayerRow& layers,
                 std::int64_t every)
    : path_(path),
      tmp_(partial_name(path)),
      has_surface_(has_surface),
      has_gains_(has_gains),
      layers_(layers),
      every_(std::max<std::int64_t>(1, every)),
      blank_(blank_columns(layers, has_surface, has_gains)) {
  file_ = std::fopen(tmp_.c_str(), "wb");
  if (file_ == nullptr) {
    throw std::runtime_error(
        fmt::format("cannot write {}: {}", tmp_.string(), std::strerror(errno)));
  }
  buf_.reserve(1 << 21);
  const auto cols = timeseries_columns(layers);
  values_.resize(cols.size());
  for (std::size_t i = 0; i < cols.size(); ++i) {
    if (i) buf_.push_back(',');
    fmt::format_to(std::back_inserter(buf_), "{}", cols[i]);
  }
  buf_.push_back('\n');
}

CsvSink::~CsvSink() {
  if (file_ != nullptr) {  // never finished (an exception unwound past it): discard
    std::fclose(file_);
    std::error_code ec;
    fs::remove(tmp_, ec);
  }
}

void CsvSink::on_row(std::int64_t k, double t, const Vec12& x, const ControlOutput& c) {
  on_sample(k, t, x, c, layers_);
}

void CsvSink::on_sample(std::int64_t /*k*/, double t, const Vec12& x, const ControlOutput& c,
                        const LayerRow& layers) {
  if (row_++ % every_ != 0) return;  // a row left out is not formatted
  // The layer groups this file was opened with (docs/metrics.md#outputs-of-a-run).
  LayerRow l = layers;
  l.wind_on = layers_.wind_on;
  l.rotors_on = layers_.rotors_on;
  l.sensors_on = layers_.sensors_on;
  row_values(t, x, c, l, has_surface_, has_gains_, values_.data());
  detail::append_csv_values(buf_, values_.data(), blank_, values_.size());
  buf_.push_back('\n');
  if (buf_.size() > (1u << 20)) flush();
}

void CsvSink::flush() {
  if (buf_.size() > 0 && std::fwrite(buf_.data(), 1, buf_.size(), file_) != buf_.size()) {
    throw std::runtime_error(fmt::format("write error on {}", tmp_.string()));
  }
  buf_.clear();
}

void CsvSink::finish() {
  flush();
  if (std::fclose(file_) != 0) {
    file_ = nullptr;
    throw std::runtime_error(fmt::format("write error on {}", tmp_.string()));
  }
  file_ = nullptr;
  fs::rename(tmp_, path_);
}

void write_file_atomic(const fs::path& path, const std::string& text) {
  const fs::path tmp = partial_name(path);
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error(fmt::format("cannot write {}", tmp.string()));
    out << text;
    out.flush();
    if (!out) throw std::runtime_error(fmt::format("write error on {}", tmp.string()));
  }
  fs::rename(tmp, path);
}

namespace {

json axes_json(const Vec6& v) {
  json j = json::object();
  for (int i = 0; i < 6; ++i) j[std::string(kAxisNames[static_cast<std::size_t>(i)])] = v[i];
  return j;
}

json opt(const std::optional<double>& v) { return v ? json(*v) : json(nullptr); }

/// docs/realistic-world.md#faults: per fault its type, fields and when it was active.
json faults_json(const Scenario& sc, const RunResult& r) {
  json out = json::array();
  for (std::size_t i = 0; i < sc.faults.size(); ++i) {
    const FaultParams& f = sc.faults[i];
    json e = {{"type", to_string(f.type)}};
    switch (f.type) {
      case FaultType::kRotor:
        e["rotor"] = f.rotor;
        e["effectiveness"] = f.effectiveness;
        break;
      case FaultType::kThrustLimit:
        e["scale"] = f.scale;
        break;
      case FaultType::kSensorDropout:
        e["channel"] = to_string(f.channel);
        break;
    }
    e["t_start"] = f.t_start;
    e["t_end"] = opt(f.t_end);
    const FaultSpan span = i < r.faults.size() ? r.faults[i] : FaultSpan{};
    e["active_from"] = opt(span.active_from);
    e["active_until"] = opt(span.active_until);
    out.push_back(e);
  }
  return out;
}

}  // namespace

std::string scenario_json(const Scenario& sc) {
  return detail::to_json(detail::scenario_tree(sc)).dump();
}

std::string summary_json(const Scenario& sc, const RunResult& r, const RunInfo& info) {
  json j;
  j["quadtwist_version"] = info.version;
  j["scenario_name"] = info.scenario_name;
  j["source"] = info.source;
  j["controller"] = std::string(to_string(sc.controller.type));
  j["status"] = r.status == RunStatus::kOk ? "ok" : "diverged";
  if (r.status == RunStatus::kDiverged) {
    j["divergence"] = {{"time", r.diverged_at}, {"reason", r.reason}};
  } else {
    j["divergence"] = nullptr;
  }
  j["samples"] = sc.samples();
  j["samples_run"] = r.samples_run;
  j["sample_time"] = sc.sample_time;
  j["final_time"] = r.final_time;
  const char* names[12] = {"x",  "y",  "z",  "phi",  "theta",  "psi",
                           "vx", "vy", "vz", "dphi", "dtheta", "dpsi"};
  json fs_json = json::object();
  for (int i = 0; i < 12; ++i) fs_json[names[i]] = r.final_state[i];
  j["final_state"] = fs_json;
  j["events"] = {{"thrust_floor", r.events.thrust_floor},
                 {"asin_clamp", r.events.asin_clamp},
                 {"max_tilt_phi", r.events.max_tilt_phi},
                 {"max_tilt_theta", r.events.max_tilt_theta}};
  const RunMetrics& m = r.metrics;
  json axes = json::object();
  const bool any = m.samples > 0;  // a run that diverged at t = 0 has no metric at all
  auto num = [any](double v) { return any ? json(v) : json(nullptr); };
  for (int i = 0; i < 6; ++i) {
    const AxisMetrics& a = m.axes[static_cast<std::size_t>(i)];
    axes[std::string(kAxisNames[static_cast<std::size_t>(i)])] = {
        {"rmse", num(a.rmse)},
        {"rmse_steady", m.steady_samples > 0 ? json(a.rmse_steady) : json(nullptr)},
        {"iae", num(a.iae)},
        {"itae", num(a.itae)},
        {"max_abs_steady", m.steady_samples > 0 ? json(a.max_abs_steady) : json(nullptr)},
        {"settling_time", opt(a.settling_time)}};
  }
  json metrics;
  metrics["settling_time"] = opt(m.settling_time);
  metrics["settle_band"] = sc.metrics.settle_band;
  metrics["steady_after"] = sc.metrics.steady_after;
  metrics["simulated_time"] = m.simulated_time;
  metrics["axes"] = axes;
  metrics["chattering"] = {{"u1", num(m.chattering[0])},
                           {"u2", num(m.chattering[1])},
                           {"u3", num(m.chattering[2])},
                           {"u4", num(m.chattering[3])}};
  metrics["rise_time"] = opt(m.rise_time);
  metrics["hf_cutoff"] = m.hf_cutoff;
  if (m.hf_fraction) {
    const Vec4& f = *m.hf_fraction;
    metrics["hf_fraction"] = {{"u1", f[0]}, {"u2", f[1]}, {"u3", f[2]}, {"u4", f[3]}};
  } else {
    metrics["hf_fraction"] = nullptr;
  }
  metrics["max_ep_steady"] = m.steady_samples > 0 ? json(m.max_ep_steady) : json(nullptr);
  metrics["max_tilt_deg"] = num(m.max_tilt_deg);
  metrics["saturation_share"] = opt(m.saturation_share);
  metrics["limited_share"] = num(m.limited_share);
  if (m.rotor_chattering) {
    const Vec4& f = *m.rotor_chattering;
    metrics["rotor_chattering"] = {{"f1", f[0]}, {"f2", f[1]}, {"f3", f[2]}, {"f4", f[3]}};
  } else {
    metrics["rotor_chattering"] = nullptr;
  }
  metrics["energy"] = {
      {"u1", m.energy[0]}, {"u2", m.energy[1]}, {"u3", m.energy[2]}, {"u4", m.energy[3]}};
  if (r.has_gains) {
    metrics["lambda1"] = {{"final", axes_json(m.lambda1_final)}, {"max", axes_json(m.lambda1_max)}};
    metrics["lambda2"] = {{"final", axes_json(m.lambda2_final)}, {"max", axes_json(m.lambda2_max)}};
  } else {
    metrics["lambda1"] = nullptr;
    metrics["lambda2"] = nullptr;
  }
  j["metrics"] = metrics;
  j["faults"] = faults_json(sc, r);
  if (!r.requirements.empty()) j["requirements"] = requirements_json(r.requirements);
  j["scenario"] = detail::to_json(detail::scenario_tree(sc));
  return j.dump(2, ' ', false, json::error_handler_t::replace) + "\n";
}

}  // namespace quadtwist
