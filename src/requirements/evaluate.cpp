// quadtwist — requirements over a run (docs/requirements.md): the signal catalogue, the
// checks of the key `requirements`, and the recorder of a run's signals.
#include "quadtwist/requirements/evaluate.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "quadtwist/io/results.hpp"
#include "quadtwist/math/math.hpp"
#include "quadtwist/requirements/robustness.hpp"

namespace quadtwist::requirements {

namespace {

// The signals beyond timeseries.csv's columns (e_p and tilt_deg are columns of it), in the order
// of derived_signals.
constexpr const char* kDerived[3] = {"e_x", "e_y", "e_z"};

LayerRow all_layers() {
  LayerRow l;
  l.wind_on = l.rotors_on = l.sensors_on = true;
  return l;
}

}  // namespace

void derived_signals(const Vec12& x, const ControlOutput& c, double (&out)[5]) noexcept {
  const Vec3 e = x.head<3>() - c.desired.head<3>();
  out[0] = e[0];
  out[1] = e[1];
  out[2] = e[2];
  out[3] = e.norm();
  const double cos_tilt = math::cos(x[3]) * math::cos(x[4]);
  out[4] = math::acos(std::clamp(cos_tilt, -1.0, 1.0)) * 180.0 / std::numbers::pi;
}

SignalCatalog signal_catalog(const Scenario& sc) {
  SignalCatalog cat;
  const LayerRow layers = layers_of(sc);
  const auto probe = make_controller(sc.controller);
  cat.names = timeseries_columns(layers);
  cat.empty = blank_columns(layers, probe->has_surface(), probe->has_gains());
  for (const char* d : kDerived) {
    cat.names.emplace_back(d);
    cat.empty.push_back(false);
  }
  cat.all_names = timeseries_columns(all_layers());
  for (const char* d : kDerived) cat.all_names.emplace_back(d);
  return cat;
}

std::vector<CheckFailure> check_requirements(const Scenario& sc) {
  std::vector<CheckFailure> out;
  if (sc.requirements.empty()) return out;
  const SignalCatalog cat = signal_catalog(sc);
  for (const Requirement& q : sc.requirements) {
    const std::string key = "requirements." + q.name;
    if (!valid_requirement_name(q.name)) {
      out.push_back({key, "a requirement's name is letters, digits, '_' and '-' only"});
      continue;
    }
    ParsedFormula f;
    try {
      f = parse_formula(q.formula);
    } catch (const FormulaError& e) {
      out.push_back({key, fmt::format("{} (at column {}):\n{}", e.reason(), e.position() + 1,
                                      caret(q.formula, e.position()))});
      continue;
    }
    for (const std::string& s : f.signals) {
      const std::size_t at = signal_position(q.formula, s);
      const auto it = std::find(cat.names.begin(), cat.names.end(), s);
      std::string why;
      if (it == cat.names.end()) {
        if (std::find(cat.all_names.begin(), cat.all_names.end(), s) != cat.all_names.end()) {
          why = fmt::format(
              "signal '{}' belongs to a layer that is off in this scenario "
              "(wind_*: wind; f1…, u*_alloc, u*_act: actuators.model: rotors; "
              "y_*: sensors)",
              s);
        } else {
          why = fmt::format(
              "unknown signal '{}' (nearest: '{}'; the signals are the columns "
              "of timeseries.csv and e_x, e_y, e_z)",
              s, nearest_name(s, cat.names));
        }
      } else if (cat.empty[static_cast<std::size_t>(it - cat.names.begin())]) {
        why = fmt::format("signal '{}' is empty for controller type {} (it has no {})", s,
                          to_string(sc.controller.type),
                          s.starts_with("s_") ? "sliding surface" : "adapted gains");
      }
      if (!why.empty()) {
        out.push_back(
            {key, fmt::format("{} (at column {}):\n{}", why, at + 1, caret(q.formula, at))});
        break;
      }
    }
  }
  return out;
}

struct Recorder::Impl {
  std::vector<std::string> requirement_names;
  std::vector<ParsedFormula> formulas;
  std::vector<std::string> names;  // every signal any requirement reads
  std::vector<int> column;         // per name: index into the row, or −(1 + derived index)
  std::vector<std::vector<double>> values;
  LayerRow layers;
  bool has_surface = true, has_gains = true;
  std::vector<double> row;
  double ts = 0.0;
};

Recorder::Recorder(const Scenario& sc, RowSink* next)
    : impl_(std::make_unique<Impl>()), next_(next) {
  Impl& m = *impl_;
  const SignalCatalog cat = signal_catalog(sc);
  m.layers = layers_of(sc);
  const auto probe = make_controller(sc.controller);
  m.has_surface = probe->has_surface();
  m.has_gains = probe->has_gains();
  m.ts = sc.sample_time;
  const std::size_t row_size = timeseries_columns(m.layers).size();
  m.row.resize(row_size);
  for (const Requirement& q : sc.requirements) {
    m.requirement_names.push_back(q.name);
    m.formulas.push_back(parse_formula(q.formula));  // checked when the scenario was read
    for (const std::string& s : m.formulas.back().signals) {
      if (std::find(m.names.begin(), m.names.end(), s) != m.names.end()) continue;
      const auto it = std::find(cat.names.begin(), cat.names.end(), s);
      const auto i = static_cast<int>(it - cat.names.begin());
      m.names.push_back(s);
      m.column.push_back(
          static_cast<std::size_t>(i) < row_size ? i : -(1 + (i - static_cast<int>(row_size))));
    }
  }
  m.values.resize(m.names.size());
  const auto n = static_cast<std::size_t>(sc.samples());
  for (auto& v : m.values) v.reserve(n);
}

Recorder::~Recorder() = default;

void Recorder::on_row(std::int64_t k, double t, const Vec12& x, const ControlOutput& c) {
  on_sample(k, t, x, c, impl_->layers);
}

void Recorder::on_sample(std::int64_t k, double t, const Vec12& x, const ControlOutput& c,
                         const LayerRow& layers) {
  if (next_ != nullptr) next_->on_sample(k, t, x, c, layers);
  Impl& m = *impl_;
  LayerRow l = layers;
  l.wind_on = m.layers.wind_on;
  l.rotors_on = m.layers.rotors_on;
  l.sensors_on = m.layers.sensors_on;
  row_values(t, x, c, l, m.has_surface, m.has_gains, m.row.data());
  double derived[5];
  derived_signals(x, c, derived);
  for (std::size_t i = 0; i < m.names.size(); ++i) {
    const int col = m.column[i];
    m.values[i].push_back(col >= 0 ? m.row[static_cast<std::size_t>(col)]
                                   : derived[static_cast<std::size_t>(-col - 1)]);
  }
}

std::vector<RequirementResult> Recorder::results(const RunResult& r) const {
  const Impl& m = *impl_;
  std::vector<RequirementResult> out;
  const bool diverged = r.status != RunStatus::kOk;
  for (std::size_t i = 0; i < m.formulas.size(); ++i) {
    const ParsedFormula& f = m.formulas[i];
    RequirementResult q;
    q.name = m.requirement_names[i];
    q.formula = f.text;
    if (diverged) {
      q.robustness = -kInf;  // a diverged run holds nothing
    } else {
      SignalValues s;
      s.sample_time = m.ts;
      s.samples = m.values.empty() ? static_cast<std::size_t>(r.samples_run) : m.values[0].size();
      for (const std::string& name : f.signals) {
        const auto it = std::find(m.names.begin(), m.names.end(), name);
        s.columns.emplace_back(m.values[static_cast<std::size_t>(it - m.names.begin())]);
      }
      q.robustness = robustness(f, s);
    }
    q.holds = !diverged && q.robustness >= 0.0;
    out.push_back(std::move(q));
  }
  return out;
}

}  // namespace quadtwist::requirements
