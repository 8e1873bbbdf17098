// quadtwist — the tuning objective over a flight set and the NLopt driver (docs/tuning.md).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <nlopt.hpp>

#include "quadtwist/metrics/named.hpp"
#include "quadtwist/sim/simulator.hpp"
#include "quadtwist/sim/time_inputs.hpp"
#include "quadtwist/tune/tune.hpp"

namespace quadtwist::tune {

namespace {

campaign::Campaign with_values(const Tuning& t, const FlightSet& set, const ControllerTuning& ct,
                               const std::vector<double>& x) {
  // After the base's sets and a label's own lines, before the draws (campaign.hpp).
  campaign::Campaign c = set.campaign;
  std::vector<std::string>& mine = c.controller_sets[ct.controller];
  for (const std::string& s : parameter_sets(t, ct, x)) mine.push_back(s);
  return c;
}

nlopt::algorithm nlopt_algorithm(const std::string& a) {
  if (a == "bobyqa") return nlopt::LN_BOBYQA;
  if (a == "neldermead") return nlopt::LN_NELDERMEAD;
  if (a == "cobyla") return nlopt::LN_COBYLA;
  if (a == "sbplx") return nlopt::LN_SBPLX;
  if (a == "crs2") return nlopt::GN_CRS2_LM;
  if (a == "isres") return nlopt::GN_ISRES;
  throw std::invalid_argument("unknown algorithm " + a);
}

const char* status_text(nlopt::result r) {
  switch (r) {
    case nlopt::SUCCESS:
      return "success";
    case nlopt::STOPVAL_REACHED:
      return "stopval reached";
    case nlopt::FTOL_REACHED:
      return "ftol reached";
    case nlopt::XTOL_REACHED:
      return "converged (xtol reached)";
    case nlopt::MAXEVAL_REACHED:
      return "budget used (max_evaluations)";
    case nlopt::MAXTIME_REACHED:
      return "maxtime reached";
    default:
      return "failure";
  }
}

struct Call {
  const std::vector<Parameter>* params;
  const std::function<double(const std::vector<double>&)>* f;
  const std::function<bool()>* stop;
  const std::function<void(std::size_t)>* on_eval;
  std::int64_t budget;
  OptimizationResult* out;
  bool budget_hit = false;
};

double trampoline(unsigned n, const double* y, double* grad, void* data) {
  (void)grad;  // derivative-free algorithms only
  Call& c = *static_cast<Call*>(data);
  if (static_cast<std::int64_t>(c.out->x.size()) >= c.budget) {
    c.budget_hit = true;
    throw nlopt::forced_stop();
  }
  if (*c.stop && (*c.stop)()) {
    c.out->stopped = true;
    throw nlopt::forced_stop();
  }
  std::vector<double> x(n);
  for (unsigned k = 0; k < n; ++k) x[k] = to_value((*c.params)[k], std::clamp(y[k], 0.0, 1.0));
  double v = (*c.f)(x);
  // Never NaN or ±∞ into NLopt (the objective is finite by construction; this is a guard).
  if (!std::isfinite(v)) v = 2.0 * kPenalty;
  c.out->x.push_back(x);
  c.out->f.push_back(v);
  const std::size_t i = c.out->f.size() - 1;
  if (v < c.out->f[c.out->best]) c.out->best = i;
  if (*c.on_eval) (*c.on_eval)(i);
  return v;
}

}  // namespace

Executor sequential() {
  return [](std::size_t n, const std::function<void(std::size_t)>& task) {
    for (std::size_t i = 0; i < n; ++i) task(i);
  };
}

Scenario flight_scenario(const Tuning& t, const FlightSet& set, const ControllerTuning& ct,
                         const std::vector<double>& x, std::int64_t i) {
  if (set.nominal) return tuned_scenario(t, ct, x);
  const campaign::Campaign c = with_values(t, set, ct, x);
  return campaign::flight_scenario(c, campaign::draw_flight(set.campaign, i), ct.controller);
}

FlightOutcome score(const Objective& o, const RunResult& r, double duration) {
  std::vector<double> parts;
  if (!o.requirement().empty()) {
    double rho = std::numeric_limits<double>::quiet_NaN();
    for (const RequirementResult& q : r.requirements) {
      if (q.name == o.requirement()) rho = q.robustness;
    }
    parts.push_back(rho);
  } else {
    for (const std::string& m : o.part_names()) parts.push_back(metric_value(r, m, duration));
  }
  return score(o, r.status == RunStatus::kOk, r.diverged_at, duration, std::move(parts));
}

FlightOutcome score(const Objective& o, bool ok, double diverged_at, double duration,
                    std::vector<double> parts) {
  FlightOutcome out;
  out.ok = ok;
  out.parts = std::move(parts);
  if (!o.requirement().empty()) {
    // Maximize ρ: minimize clamp(−ρ, −P, P); a diverged flight or a NaN ρ gets P.
    out.diverged_at = ok ? 0.0 : diverged_at;
    const double rho = out.parts[0];
    out.value = ok && !std::isnan(rho) ? std::clamp(-rho, -kPenalty, kPenalty) : kPenalty;
    return out;
  }
  if (!out.ok) {
    // J_f = P·(1 + (T − t_d)/T): the earlier the divergence, the larger (docs/tuning.md: finite).
    const double td = std::clamp(diverged_at, 0.0, duration);
    out.diverged_at = diverged_at;
    out.value = kPenalty * (1.0 + (duration > 0.0 ? (duration - td) / duration : 1.0));
    return out;
  }
  double j = out.parts[0];
  for (std::size_t i = 0; i < o.plus.size(); ++i) {
    if (o.plus[i].second != 0.0) j += o.plus[i].second * out.parts[i + 1];
  }
  out.value = std::isnan(j) ? 2.0 * kPenalty : std::min(j, kPenalty);
  return out;
}

Evaluation evaluate(const Tuning& t, const FlightSet& set, const ControllerTuning& ct,
                    const std::vector<double>& x, const Executor& ex) {
  const auto n = static_cast<std::size_t>(set.size());
  Evaluation e;
  e.flights.resize(n);
  const std::size_t parts = t.objective.part_names().size();
  const campaign::Campaign c = set.nominal ? campaign::Campaign{} : with_values(t, set, ct, x);
  TimeInputsCache inputs;  // the flights of the set share the reference and disturbance
  ex(n, [&](std::size_t i) {
    FlightOutcome& out = e.flights[i];
    try {
      const Scenario sc =
          set.nominal ? tuned_scenario(t, ct, x)
                      : campaign::flight_scenario(
                            c, campaign::draw_flight(set.campaign, static_cast<std::int64_t>(i)),
                            ct.controller);
      const std::shared_ptr<const TimeInputs> table = inputs.get(sc);
      out = score(t.objective, simulate(sc, nullptr, nullptr, nullptr, table.get()), sc.duration);
    } catch (const InputError&) {
      out = FlightOutcome{};
      out.failed = true;
      out.value = 2.0 * kPenalty;
      out.parts.assign(parts, std::numeric_limits<double>::infinity());
    }
  });
  // Reduce in flight order: the result does not depend on the executor.
  std::vector<double> values;
  for (const FlightOutcome& f : e.flights) {
    values.push_back(f.value);
    if (f.failed) {
      ++e.failed;
    } else if (!f.ok) {
      ++e.diverged;
    }
  }
  e.objective = aggregate(t.aggregate_by, values);
  for (std::size_t p = 0; p < parts; ++p) {
    std::vector<double> v;
    for (const FlightOutcome& f : e.flights) {
      if (f.ok && std::isfinite(f.parts[p])) v.push_back(f.parts[p]);
    }
    e.parts.push_back(aggregate(t.aggregate_by, v));
  }
  return e;
}

OptimizationResult minimize(const std::vector<Parameter>& params, const std::vector<double>& x0,
                            const Optimizer& opt,
                            const std::function<double(const std::vector<double>&)>& f,
                            const std::function<bool()>& stop,
                            const std::function<void(std::size_t)>& on_eval) {
  OptimizationResult out;
  const auto n = static_cast<unsigned>(params.size());
  // NLopt's global algorithms draw from its own generator: seed it before every run
  // (docs/tuning.md).
  nlopt::srand(static_cast<unsigned long>(opt.seed));
  nlopt::opt o(nlopt_algorithm(opt.algorithm), n);
  o.set_lower_bounds(std::vector<double>(n, 0.0));
  o.set_upper_bounds(std::vector<double>(n, 1.0));
  o.set_maxeval(static_cast<int>(std::min<std::int64_t>(opt.max_evaluations, 2'000'000'000)));
  o.set_xtol_abs(1e-9);  // in y ∈ [0, 1]: converged when the steps are below 1e-9 of the range
  o.set_initial_step(0.25);
  Call call{&params, &f, &stop, &on_eval, opt.max_evaluations, &out};
  o.set_min_objective(trampoline, &call);
  std::vector<double> y(n);
  for (unsigned k = 0; k < n; ++k) y[k] = to_unit(params[k], x0[k]);
  double fval = 0.0;
  try {
    out.nlopt_status = status_text(o.optimize(y, fval));
  } catch (const nlopt::forced_stop&) {
    out.nlopt_status = call.budget_hit ? status_text(nlopt::MAXEVAL_REACHED) : "stopped";
  } catch (const nlopt::roundoff_limited&) {
    out.nlopt_status = "roundoff limited";
  } catch (const std::runtime_error& e) {
    // NLopt's own failure: the record stands, the best so far is reported.
    out.nlopt_status = fmt::format("NLopt failure: {}", e.what());
  }
  if (call.budget_hit && !out.stopped) out.nlopt_status = status_text(nlopt::MAXEVAL_REACHED);
  return out;
}

}  // namespace quadtwist::tune
