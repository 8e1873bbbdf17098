// quadtwist — sections 1–6 of `reproduce`: the nine runs and their numbers
// (study/reproduce_paper.hpp, docs/metrics.md#how-reproduce-reads-the-papers-claims).
#include "quadtwist/study/reproduce_paper.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <system_error>

#include "quadtwist/control/controller.hpp"
#include "quadtwist/control/theory.hpp"
#include "quadtwist/disturbance/disturbance.hpp"

namespace quadtwist::study {

namespace fs = std::filesystem;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Plan {
  const char *preset, *controller, *label;
};
// In PaperRun order.
constexpr std::array<Plan, kPaperRunCount> kPlan = {{
    {"paper-eq1", "astsmc", "paper-eq1 · astsmc"},
    {"paper", "astsmc", "paper · astsmc"},
    {"paper-deadband", "astsmc", "paper-deadband · astsmc"},
    {"paper", "stsmc", "paper · stsmc"},
    {"paper", "smc", "paper · smc"},
    {"paper", "pid", "paper · pid"},
    {"paper-eq1", "stsmc", "paper-eq1 · stsmc"},
    {"paper-eq1", "smc", "paper-eq1 · smc"},
    {"paper-eq1", "pid", "paper-eq1 · pid"},
}};

bool ok(const RunRecord& r) { return r.result.status == RunStatus::kOk; }

SlidingRow sliding_row(const RunRecord& r, PaperRun i, double tol, double tol_fine,
                       bool divergence_is_never) {
  SlidingRow row;
  row.run = i;
  row.diverged = !ok(r);
  row.divergence_is_never = divergence_is_never;
  row.within_tol = divergence_is_never && row.diverged ? std::nullopt : r.windows.s_converged(tol);
  row.within_fine = row.diverged ? std::nullopt : r.windows.s_converged(tol_fine);
  row.max_abs_s_last_second = max_abs_s_last_second(r);
  return row;
}

GainRow gain_row(const RunRecord& r, PaperRun i) {
  return {i,
          lambda1_at(r, 0.5),
          lambda1_at(r, 4.5),
          lambda1_at(r, 9.5),
          r.result.metrics.lambda1_final[0],
          late_growth(r)};
}

}  // namespace

std::vector<RunRecord> paper_runs(const std::vector<std::string>& sets, const fs::path& out) {
  std::vector<RunRecord> runs;
  for (const Plan& p : kPlan) {
    std::vector<std::string> s = sets;
    s.push_back(std::string("controller.type=") + p.controller);
    RunRecord r;
    r.loaded = load_scenario(p.preset, s);
    r.label = p.label;
    r.scenario = p.preset;
    r.dir = out / "runs" / p.preset / p.controller;
    runs.push_back(std::move(r));
  }
  return runs;
}

double lambda1_at(const RunRecord& r, double t, int axis) {
  const auto& w = r.windows.windows();
  const auto i = static_cast<std::size_t>(std::max(0.0, std::floor(t)));
  if (i >= w.size() || w[i].rows == 0) return kNaN;
  return w[i].lambda1_end[axis];
}

double late_growth(const RunRecord& r) {
  const auto& w = r.windows.windows();
  const std::size_t n = w.size();
  if (n < 4) return kNaN;
  double worst = 0.0;
  for (int a = 0; a < 3; ++a) {
    double q3 = 0.0, q4 = 0.0;
    std::size_t n3 = 0, n4 = 0;
    for (std::size_t i = n / 2; i < n; ++i) {
      if (i < 3 * n / 4) {
        q3 += w[i].lambda1_end[a];
        ++n3;
      } else {
        q4 += w[i].lambda1_end[a];
        ++n4;
      }
    }
    const double l_max = r.result.metrics.lambda1_max[a];
    if (n3 > 0 && n4 > 0 && l_max > 0.0) {
      worst =
          std::max(worst, (q4 / static_cast<double>(n4) - q3 / static_cast<double>(n3)) / l_max);
    }
  }
  return worst;
}

bool settles_faster(const RunRecord& a, const RunRecord& b) {
  const auto& ta = a.result.metrics.settling_time;
  const auto& tb = b.result.metrics.settling_time;
  return ok(a) && ta && (!tb || *ta < 0.95 * *tb);
}

double max_abs_s_last_second(const RunRecord& r) {
  const auto& w = r.windows.windows();
  return w.empty() ? std::numeric_limits<double>::infinity() : w.back().max_abs_s_pos;
}

bool less_chattering(const RunRecord& a, const RunRecord& b, double factor) {
  for (int u = 0; u < 4; ++u) {
    if (!(a.result.metrics.chattering[u] * factor <= b.result.metrics.chattering[u])) return false;
  }
  return true;
}

Vec4 chattering_ratio(const RunRecord& a, const RunRecord& b) {
  const Vec4& x = a.result.metrics.chattering;
  const Vec4& y = b.result.metrics.chattering;
  return Vec4(y[0] / x[0], y[1] / x[1], y[2] / x[2], y[3] / x[3]);
}

PaperStudy paper_study(std::vector<RunRecord> runs, const fs::path& out,
                       const std::vector<std::string>& sets) {
  PaperStudy p;
  p.out = out;
  p.sets = sets;
  p.runs = std::move(runs);
  const RunRecord& eq1 = p.run(kEq1Astsmc);
  const RunRecord& paper = p.run(kPaperAstsmc);
  const RunRecord& fix = p.run(kDeadbandAstsmc);
  const RunRecord& smc_att = p.run(kPaperSmc);
  const RunRecord& smc_none = p.run(kEq1Smc);
  const Scenario& sc = p.scenario();
  const ControllerParams& c = sc.controller;

  p.lambda2_0 = lambda2_of(c.lambda1_init[0], c.chi[0], c.epsilon[0]);
  p.delta = DisturbanceModel(sc.disturbance).derivative_bound();

  p.sliding = {sliding_row(eq1, kEq1Astsmc, p.s_tol, p.s_tol_fine, false),
               sliding_row(paper, kPaperAstsmc, p.s_tol, p.s_tol_fine, true),
               sliding_row(fix, kDeadbandAstsmc, p.s_tol, p.s_tol_fine, false)};
  p.mu_fix = fix.loaded.scenario.controller.mu.maxCoeff();
  p.fix_within_band = fix.windows.s_converged(2.0 * p.mu_fix);
  p.claim1 = {p.sliding[1].within_tol.has_value(), p.sliding[0].within_tol.has_value()};

  p.claim2 = {settles_faster(paper, smc_att), settles_faster(eq1, smc_none)};
  p.claim3 = {steady_rmse_norm(paper) < steady_rmse_norm(smc_att),
              steady_rmse_norm(eq1) < steady_rmse_norm(smc_none)};
  p.claim4 = {less_chattering(paper, smc_att, p.chattering_factor),
              less_chattering(eq1, smc_none, p.chattering_factor)};
  p.fix_less_chattering = less_chattering(fix, smc_att, p.chattering_factor);

  p.gains = {gain_row(paper, kPaperAstsmc), gain_row(eq1, kEq1Astsmc),
             gain_row(fix, kDeadbandAstsmc)};
  p.adapt_rate = c.omega1[0] * std::sqrt(c.gamma1[0] / 2.0);
  p.claim5 = {ok(paper) && p.gains[0].late_growth <= p.adapt_limit,
              p.gains[1].late_growth <= p.adapt_limit};

  p.bound_x = lambda1_bound(c.epsilon[0], c.chi[0], p.delta[0]);
  p.bound_no_disturbance = lambda1_bound(c.epsilon[0], c.chi[0], 0.0);
  p.bound_time = std::isfinite(p.bound_x) ? (p.bound_x - c.lambda1_init[0]) / p.adapt_rate : kNaN;
  p.tilt30 = paper.windows.tilt_exceeds(30.0 * std::numbers::pi / 180.0);

  const std::size_t nw = std::max(
      {paper.windows.windows().size(), eq1.windows.windows().size(), fix.windows.windows().size()});
  for (std::size_t i = 0; i < nw; ++i) {
    WindowRow row;
    if (const auto& w = paper.windows.windows(); i < w.size()) {
      row.paper_lambda1 = w[i].lambda1_end[0];
      row.paper_tilt_deg = w[i].max_tilt * 180.0 / std::numbers::pi;
      row.paper_max_ep = w[i].max_pos_error;
      row.paper_tv_u2 = paper.windows.tv_per_second(i)[1];
    }
    if (const auto& w = eq1.windows.windows(); i < w.size()) {
      row.eq1_lambda1 = w[i].lambda1_end[0];
      row.eq1_tv_u2 = eq1.windows.tv_per_second(i)[1];
    }
    if (const auto& w = fix.windows.windows(); i < w.size()) {
      row.fix_lambda1 = w[i].lambda1_end[0];
      row.fix_max_ep = w[i].max_pos_error;
    }
    p.windows.push_back(row);
  }
  return p;
}

PaperStudy reproduce_paper(const ReproduceOptions& o, const LogFn& log) {
  std::vector<RunRecord> runs = paper_runs(o.sets, o.out);
  std::error_code ec;
  fs::create_directories(o.out, ec);
  if (ec || !fs::is_directory(o.out))
    throw InputError("--out " + o.out.string(), "", "cannot create the directory");
  log(fmt::format("reproduce: {} runs into {}", runs.size(), o.out.string()));
  // Each CSV is thinned as it is written; the series stays in memory for the figures
  // (docs/figures.md#from-memory).
  RunOptions ro;
  ro.every = o.full ? 1 : o.timeseries_every;
  ro.keep_series = o.plots;
  run_all(runs, ro, o.jobs, [&](const RunRecord& r, std::size_t n) {
    log(fmt::format(
        "  [{}/{}] {:<28} {}", n, runs.size(), r.label,
        ok(r) ? std::string("ok") : fmt::format("diverged at t = {:.3f} s", r.result.diverged_at)));
  });
  return paper_study(std::move(runs), o.out, o.sets);
}

}  // namespace quadtwist::study
