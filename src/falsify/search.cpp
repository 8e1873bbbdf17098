// quadtwist — the searches of a falsification (falsify/falsify.hpp, docs/falsify.md#algorithms):
// one evaluation, the designs (uniform, Latin hypercube), NLopt's local and global methods with
// restarts, and `auto`.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <nlopt.hpp>
#include <numeric>

#include "quadtwist/falsify/falsify.hpp"
#include "quadtwist/random/streams.hpp"
#include "quadtwist/sim/simulator.hpp"

namespace quadtwist::falsify {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// u(e, j, tag) of the header: (r0 + 0.5)·2⁻³² of counter (e, j, tag, 0) under seed s.
double unit(std::uint64_t s, std::int64_t e, std::size_t j, std::uint32_t tag) {
  const random::Words w = random::philox_counter(
      s, {static_cast<std::uint32_t>(e), static_cast<std::uint32_t>(j), tag, 0u});
  return random::uniform(w[0]);
}

nlopt::algorithm nlopt_algorithm(const std::string& a) {
  if (a == "bobyqa") return nlopt::LN_BOBYQA;
  if (a == "neldermead") return nlopt::LN_NELDERMEAD;
  if (a == "cobyla") return nlopt::LN_COBYLA;
  if (a == "sbplx") return nlopt::LN_SBPLX;
  if (a == "crs2") return nlopt::GN_CRS2_LM;
  if (a == "isres") return nlopt::GN_ISRES;
  if (a == "esch") return nlopt::GN_ESCH;
  return nlopt::GN_DIRECT_L_RAND;  // direct_l
}

bool is_local(const std::string& a) {
  return a == "bobyqa" || a == "neldermead" || a == "cobyla" || a == "sbplx";
}

/// One search's bookkeeping: the kept evaluations, the budget and the stop rule.
class Search {
 public:
  Search(const Problem& p, std::size_t c, std::int64_t run, const Parallel& parallel,
         const std::function<void(std::size_t)>& on_eval)
      : p_(p), parallel_(parallel), on_eval_(on_eval) {
    rec_.controller = c;
    rec_.run = run;
    seed_ = p.seed + static_cast<std::uint64_t>(run) - 1u;
  }

  [[nodiscard]] bool done() const noexcept { return done_; }
  [[nodiscard]] std::uint64_t seed() const noexcept { return seed_; }
  [[nodiscard]] std::size_t dims() const noexcept { return p_.search.size(); }
  [[nodiscard]] std::int64_t remaining() const noexcept {
    return p_.max_evaluations - static_cast<std::int64_t>(rec_.evaluations.size());
  }
  [[nodiscard]] const std::vector<Evaluation>& kept() const noexcept { return rec_.evaluations; }
  [[nodiscard]] const std::vector<double>& unit_of(std::size_t i) const { return units_[i]; }

  /// Evaluates the points of a design, in parallel chunks, keeping them in order until the
  /// search is done (a point after a falsification with stop first is never kept).
  void design(const std::vector<std::vector<double>>& ys) {
    constexpr std::size_t kChunk = 16;
    for (std::size_t b = 0; b < ys.size() && !done_; b += kChunk) {
      const std::size_t n =
          std::min({kChunk, ys.size() - b, static_cast<std::size_t>(remaining())});
      std::vector<Evaluation> out(n);
      parallel_(n, [&](std::size_t i) {
        out[i] = evaluate(p_, rec_.controller, flown_values(p_, ys[b + i]));
      });
      for (std::size_t i = 0; i < n && !done_; ++i) keep(std::move(out[i]), ys[b + i]);
    }
  }

  /// Evaluates one point now; returns its objective.
  double one(const std::vector<double>& y) {
    Evaluation e = evaluate(p_, rec_.controller, flown_values(p_, y));
    const double f = e.objective(p_.requirement_index);
    keep(std::move(e), y);
    return f;
  }

  /// One NLopt run from y0 (local: `step` and the convergence test), or a global one.
  /// Returns the evaluations it kept.
  std::size_t nlopt_run(nlopt::algorithm alg, std::vector<double> y0, double step) {
    const auto d = static_cast<unsigned>(dims());
    const std::size_t before = rec_.evaluations.size();
    if (done_) return 0;
    try {
      nlopt::opt o(alg, d);
      o.set_lower_bounds(std::vector<double>(d, 0.0));
      o.set_upper_bounds(std::vector<double>(d, 1.0));
      o.set_maxeval(static_cast<int>(std::min<std::int64_t>(remaining(), 2'000'000'000)));
      o.set_xtol_abs(1e-4);
      if (step > 0.0) o.set_initial_step(step);
      o.set_min_objective(&Search::trampoline, this);
      double f = 0.0;
      (void)o.optimize(y0, f);
    } catch (const nlopt::forced_stop&) {
    } catch (const nlopt::roundoff_limited&) {
    } catch (const std::invalid_argument&) {
    } catch (const std::runtime_error&) {
      // NLopt's own failure: what it evaluated stands; the caller restarts.
    }
    return rec_.evaluations.size() - before;
  }

  RunRecord finish() && { return std::move(rec_); }

 private:
  static double trampoline(unsigned n, const double* y, double* grad, void* data) {
    (void)grad;  // derivative-free methods only
    auto& s = *static_cast<Search*>(data);
    if (s.done_) throw nlopt::forced_stop();
    std::vector<double> yy(y, y + n);
    for (double& v : yy) v = std::clamp(v, 0.0, 1.0);
    return s.one(yy);
  }

  void keep(Evaluation e, const std::vector<double>& y) {
    e.number = static_cast<std::int64_t>(rec_.evaluations.size()) + 1;
    const double f = e.objective(p_.requirement_index);
    const double rho = e.rho[p_.requirement_index];
    rec_.evaluations.push_back(std::move(e));
    units_.push_back(y);
    const std::size_t i = rec_.evaluations.size() - 1;
    if (f < rec_.evaluations[rec_.best].objective(p_.requirement_index)) rec_.best = i;
    if (on_eval_) on_eval_(rec_.evaluations.size());
    if ((p_.stop_first && rho < 0.0) || remaining() <= 0) done_ = true;
  }

  const Problem& p_;
  const Parallel& parallel_;
  const std::function<void(std::size_t)>& on_eval_;
  RunRecord rec_;
  std::vector<std::vector<double>> units_;
  std::uint64_t seed_ = 1;
  bool done_ = false;
};

std::vector<double> restart_point(std::uint64_t s, std::int64_t k, std::size_t d) {
  std::vector<double> y(d);
  for (std::size_t j = 0; j < d; ++j) y[j] = unit(s, k, j, 4);
  return y;
}

/// Local searches from `starts` in turn, then from uniform points, until the budget ends.
void local_restarts(Search& s, nlopt::algorithm alg, double step,
                    std::vector<std::vector<double>> starts) {
  std::int64_t k = 0;
  std::size_t next = 0;
  while (!s.done()) {
    std::vector<double> y0 =
        next < starts.size() ? starts[next++] : restart_point(s.seed(), ++k, s.dims());
    // A run that evaluates nothing (NLopt refused the problem) is replaced by its start point,
    // so every pass makes progress.
    if (s.nlopt_run(alg, y0, step) == 0 && !s.done()) (void)s.one(y0);
  }
}

}  // namespace

const char* to_string(Status s) noexcept {
  switch (s) {
    case Status::kOk:
      return "ok";
    case Status::kDiverged:
      return "diverged";
    case Status::kInvalid:
      return "invalid";
  }
  return "ok";
}

double Evaluation::objective(std::size_t requirement) const noexcept {
  if (status == Status::kInvalid) return kPenalty;
  const double r = rho[requirement];
  if (std::isnan(r)) return kPenalty;
  return std::clamp(r, -kPenalty, kPenalty);
}

std::optional<std::int64_t> RunRecord::first_falsification(std::size_t requirement) const {
  for (const Evaluation& e : evaluations) {
    if (e.rho[requirement] < 0.0) return e.number;
  }
  return std::nullopt;
}

Evaluation evaluate(const Problem& p, std::size_t c, const std::vector<double>& x) {
  Evaluation e;
  e.values = x;
  Scenario sc;
  try {
    sc = point_scenario(p, c, x);
  } catch (const InputError& err) {
    e.status = Status::kInvalid;
    e.reason = fmt::format("{}: {}", err.key(), err.reason());
    e.rho.assign(p.requirement_names.size(), kNaN);
    return e;
  }
  const RunResult r = simulate(sc);
  e.status = r.status == RunStatus::kOk ? Status::kOk : Status::kDiverged;
  if (e.status == Status::kDiverged) e.reason = r.reason;
  for (const std::string& name : p.requirement_names) {
    double rho = kNaN;
    for (const RequirementResult& q : r.requirements) {
      if (q.name == name) rho = q.robustness;
    }
    e.rho.push_back(rho);
  }
  return e;
}

std::vector<double> random_point(std::uint64_t s, std::int64_t e, std::size_t d) {
  std::vector<double> y(d);
  for (std::size_t j = 0; j < d; ++j) y[j] = unit(s, e, j, 1);
  return y;
}

std::vector<std::vector<double>> latin_hypercube(std::uint64_t s, std::int64_t n, std::size_t d) {
  const auto m = static_cast<std::size_t>(n);
  std::vector<std::vector<double>> y(m, std::vector<double>(d));
  std::vector<std::size_t> order(m);
  std::vector<std::uint32_t> key(m);
  for (std::size_t j = 0; j < d; ++j) {
    for (std::size_t e = 0; e < m; ++e) {
      key[e] = random::philox_counter(
          s, {static_cast<std::uint32_t>(e), static_cast<std::uint32_t>(j), 2u, 0u})[0];
    }
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return key[a] < key[b]; });
    // π_j(e): the rank of e's key; point e lies in stratum π_j(e).
    for (std::size_t rank = 0; rank < m; ++rank) {
      const std::size_t e = order[rank];
      y[e][j] = (static_cast<double>(rank) + unit(s, static_cast<std::int64_t>(e), j, 3)) /
                static_cast<double>(m);
    }
  }
  return y;
}

std::int64_t auto_design_size(std::int64_t budget, std::size_t d) noexcept {
  const std::int64_t quarter = (budget + 3) / 4;
  const std::int64_t floor = std::min<std::int64_t>(budget, 2 * static_cast<std::int64_t>(d) + 2);
  return std::max(floor, quarter);
}

RunRecord search(const Problem& p, std::size_t c, std::int64_t run, const Parallel& parallel,
                 const std::function<void(std::size_t)>& on_eval) {
  Search s(p, c, run, parallel, on_eval);
  const std::size_t d = p.search.size();
  const std::string& a = p.algorithm;
  if (a == "random") {
    // Proposed in chunks: point e is the same however many are asked at once.
    std::int64_t e = 0;
    while (!s.done()) {
      std::vector<std::vector<double>> ys;
      for (std::int64_t i = 0; i < std::min<std::int64_t>(64, s.remaining()); ++i) {
        ys.push_back(random_point(s.seed(), e++, d));
      }
      s.design(ys);
    }
  } else if (a == "lhs") {
    s.design(latin_hypercube(s.seed(), p.max_evaluations, d));
  } else if (is_local(a)) {
    local_restarts(s, nlopt_algorithm(a), 0.25, {std::vector<double>(d, 0.5)});
  } else if (a == "auto") {
    s.design(latin_hypercube(s.seed(), auto_design_size(p.max_evaluations, d), d));
    if (!s.done()) {
      std::vector<std::size_t> order(s.kept().size());
      std::iota(order.begin(), order.end(), std::size_t{0});
      std::stable_sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) {
        return s.kept()[x].objective(p.requirement_index) <
               s.kept()[y].objective(p.requirement_index);
      });
      std::vector<std::vector<double>> starts;
      for (std::size_t i : order) starts.push_back(s.unit_of(i));
      local_restarts(s, nlopt::LN_SBPLX, 0.1, std::move(starts));
    }
  } else {
    // Global: NLopt's generator seeded per start (it is per thread: the whole run is here).
    std::int64_t k = 0;
    while (!s.done()) {
      nlopt::srand(static_cast<unsigned long>(s.seed() + 7919u * static_cast<std::uint64_t>(k)));
      std::vector<double> y0 = k == 0 ? std::vector<double>(d, 0.5) : restart_point(s.seed(), k, d);
      if (s.nlopt_run(nlopt_algorithm(a), y0, 0.0) == 0 && !s.done()) (void)s.one(y0);
      ++k;
    }
  }
  return std::move(s).finish();
}

}  // namespace quadtwist::falsify
