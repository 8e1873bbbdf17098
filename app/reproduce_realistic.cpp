// quadtwist CLI — `reproduce`, section 7: the realistic world (wind, rotors, sensors;
// docs/realistic-world.md#wind, docs/realistic-world.md#rotors-and-motors,
// docs/realistic-world.md#sensors, docs/scenario-reference.md#presets). Every controller flies
// `paper-wind` and `paper-realistic`; then, to say *why* a controller fails (measured, not
// guessed), each layer is removed from paper-realistic one at a time, and added alone to the ideal
// paper-deadband world.
#include "reproduce_realistic.hpp"

#include <fmt/format.h>

#include <cmath>
#include <iostream>
#include <string>
#include <vector>

#include "commands.hpp"

namespace quadtwist::app {

namespace fs = std::filesystem;

namespace {

struct Ctl {
  std::string key, label;
  std::vector<std::string> sets;
};

const std::vector<Ctl>& controllers() {
  static const std::vector<Ctl> k = {
      {"astsmc-paper",
       "astsmc, the paper's law",
       {"controller.type=astsmc", "controller.adaptation=paper", "controller.mu=0"}},
      {"astsmc-deadband",
       "astsmc, dead band",
       {"controller.type=astsmc", "controller.adaptation=shtessel", "controller.mu=0.05"}},
      {"stsmc", "stsmc", {"controller.type=stsmc"}},
      {"smc", "smc", {"controller.type=smc"}},
      {"pid", "pid", {"controller.type=pid"}},
  };
  return k;
}

struct Variant {
  std::string key, label, preset;
  std::vector<std::string> sets;
};

const std::vector<std::string> kNoDelay = {
    "sensors.position.delay=0",  "sensors.velocity.delay=0",   "sensors.attitude.delay=0",
    "sensors.rates.delay=0",     "sensors.position.rate=1000", "sensors.velocity.rate=1000",
    "sensors.attitude.rate=1000"};
const std::vector<std::string> kNoNoise = {"sensors.position.std=0",  "sensors.velocity.std=0",
                                           "sensors.attitude.std=0",  "sensors.rates.std=0",
                                           "sensors.position.bias=0", "sensors.velocity.bias=0",
                                           "sensors.attitude.bias=0", "sensors.rates.bias=0"};

std::vector<std::string> cat(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

/// One layer removed from paper-realistic.
const std::vector<Variant>& removals() {
  static const std::vector<Variant> k = {
      {"none", "nothing removed (paper-realistic)", "paper-realistic", {}},
      {"lag", "no motor lag (time_constant 0)", "paper-realistic", {"actuators.time_constant=0"}},
      {"limits",
       "wide thrust limits (speed_max 10⁴ rad/s)",
       "paper-realistic",
       {"actuators.speed_max=10000"}},
      {"actuators", "ideal actuators", "paper-realistic", {"actuators.model=ideal"}},
      {"delay", "no sensor delay or hold", "paper-realistic", kNoDelay},
      {"noise", "no sensor noise or bias", "paper-realistic", kNoNoise},
      {"sensors", "ideal sensors", "paper-realistic", {"sensors.model=ideal"}},
      {"drag",
       "drag known to the controller (0.4)",
       "paper-realistic",
       {"controller.model.drag=0.4"}},
      {"turbulence", "no turbulence", "paper-realistic", {"wind.turbulence.model=none"}},
      {"wind",
       "no wind at all",
       "paper-realistic",
       {"wind.mean=[0,0,0]", "wind.gusts=[]", "wind.turbulence.model=none"}},
  };
  return k;
}

/// One layer added alone to the ideal paper-deadband world.
const std::vector<Variant>& additions() {
  static const std::vector<Variant> k = {
      {"none", "nothing added (paper-deadband)", "paper-deadband", {}},
      {"drag",
       "unknown drag (vehicle 0.4, controller 0.02)",
       "paper-deadband",
       {"vehicle.drag=0.4", "vehicle.rot_drag=0.02", "controller.model.drag=0.02",
        "controller.model.rot_drag=0.02"}},
      {"wind",
       "wind, paper drag (0.02, known)",
       "paper-wind",
       {"vehicle.drag=0.02", "controller.model.drag=0.02"}},
      {"rotors",
       "rotors without lag",
       "paper-deadband",
       {"actuators.model=rotors", "actuators.time_constant=0"}},
      {"lag", "rotors with 50 ms lag", "paper-deadband", {"actuators.model=rotors"}},
      {"delay", "sensor delay and hold only", "paper-deadband",
       cat({"sensors.model=noisy"}, kNoNoise)},
      {"noise", "sensor noise and bias only", "paper-deadband",
       cat({"sensors.model=noisy"}, kNoDelay)},
      {"sensors", "noisy, delayed sensors", "paper-deadband", {"sensors.model=noisy"}},
  };
  return k;
}

enum class Outcome { kTracks, kLoses, kDiverges };

// Tracking as the campaign criterion reads it: ok, steady ‖e_p‖ RMSE ≤ 5 cm, tilt ≤ 60°.
constexpr double kRmseBound = 0.05, kTiltBound = 60.0;

Outcome outcome(const RunRecord& r) {
  if (r.result.status != RunStatus::kOk) return Outcome::kDiverges;
  const double e = steady_rmse_norm(r);
  return e <= kRmseBound && r.result.metrics.max_tilt_deg <= kTiltBound ? Outcome::kTracks
                                                                        : Outcome::kLoses;
}

std::string cell(const RunRecord& r) {
  switch (outcome(r)) {
    case Outcome::kTracks:
      return fmt::format("tracks ({:.3g} m)", steady_rmse_norm(r));
    case Outcome::kLoses:
      return fmt::format("**loses** ({:.3g} m, {:.0f}°)", steady_rmse_norm(r),
                         r.result.metrics.max_tilt_deg);
    case Outcome::kDiverges:
      return fmt::format("**diverges** at {:.2f} s", r.result.diverged_at);
  }
  return "?";
}

std::string g3(double v) { return std::isfinite(v) ? fmt::format("{:.3g}", v) : "—"; }

std::string join_labels(const std::vector<std::string>& v) {
  if (v.empty()) return "none";
  std::string s;
  for (std::size_t i = 0; i < v.size(); ++i) {
    s += (i == 0 ? "" : (i + 1 == v.size() ? " and " : ", ")) + v[i];
  }
  return s;
}

RunRecord make(const std::string& preset, const std::vector<std::string>& user_sets,
               const std::vector<std::string>& variant_sets, const Ctl& c, const fs::path& dir,
               const std::string& label) {
  RunRecord r;
  r.loaded = load_scenario(preset, cat(cat(user_sets, variant_sets), c.sets));
  r.label = label;
  r.colour_key = c.key == "astsmc-deadband" ? "astsmc-deadband" : "";
  r.scenario = preset;
  r.dir = dir;
  return r;
}

}  // namespace

RealisticSection realistic_section(const ReproduceArgs& a, const fs::path& out) {
  RealisticSection res;
  const auto& ctls = controllers();
  // Main runs, with time series (their figures are shown).
  std::vector<RunRecord> main;
  for (const char* preset : {"paper-wind", "paper-realistic"}) {
    for (const Ctl& c : ctls) {
      main.push_back(make(preset, a.sets, {}, c, out / "runs" / preset / c.key,
                          fmt::format("{} · {}", preset, c.label)));
    }
  }
  // Ablations: summaries only.
  std::vector<RunRecord> rem, add;
  for (const Variant& v : removals()) {
    for (const Ctl& c : ctls) {
      rem.push_back(make(v.preset, a.sets, v.sets, c,
                         out / "runs" / "realistic-without" / v.key / c.key,
                         fmt::format("without {} · {}", v.key, c.key)));
    }
  }
  for (const Variant& v : additions()) {
    for (const Ctl& c : ctls) {
      add.push_back(make(v.preset, a.sets, v.sets, c, out / "runs" / "ideal-plus" / v.key / c.key,
                         fmt::format("plus {} · {}", v.key, c.key)));
    }
  }
  std::cerr << fmt::format("reproduce: the realistic world, {} runs and {} ablation runs\n",
                           main.size(), rem.size() + add.size());
  run_with_progress(main, true, a.jobs);
  run_with_progress(rem, false, a.jobs);
  run_with_progress(add, false, a.jobs);
  const std::size_t nc = ctls.size();

  std::string md;
  auto out_md = [&md](const std::string& s) { md += s; };
  out_md("## 7. The realistic world: wind, rotors, sensors\n\n");
  out_md(
      "The paper claims robustness \"to external disturbances and model uncertainties\" but "
      "flies only in an ideal world. Here every controller flies two harder worlds "
      "(docs/realistic-world.md):\n\n"
      "- `paper-wind`: `paper-deadband` in moderate Dryden turbulence (w20 = 15.43 m/s), a "
      "2 m/s mean wind and a 3 m/s gust at t = 8 s, with a real rotor drag of 0.4 N·s/m that "
      "the controller does not know (it believes the paper's 0.02);\n"
      "- `paper-realistic`: `paper-wind` flown through four rotors (X layout, 5 N each, PX4 "
      "sequential desaturation, 50 ms motor lag) with noisy, delayed sensors (motion capture "
      "at 200 Hz with 5 ms delay, a gyro at 1 kHz).\n\n"
      "The paper's law is astsmc with `adaptation: paper, mu: 0`; the dead band is the fix of "
      "section 4. A controller **tracks** when it does not diverge, its steady RMSE ‖e_p‖ "
      "(t ≥ 5 s) is at most 5 cm and its tilt stays within 60°; otherwise it **loses** "
      "tracking or **diverges**.\n\n");
  int preset_index = 0;
  for (const char* preset : {"paper-wind", "paper-realistic"}) {
    out_md(fmt::format("### `{}`\n\n", preset));
    out_md(
        "| controller | status | steady RMSE ‖e_p‖ [m] | max tilt [°] | saturated share | "
        "rotor chattering [N/s] | max λ1 (x) | outcome |\n|---|---|---|---|---|---|---|---|\n");
    for (std::size_t i = 0; i < nc; ++i) {
      const RunRecord& r = main[static_cast<std::size_t>(preset_index) * nc + i];
      const RunMetrics& m = r.result.metrics;
      const std::string st = r.result.status == RunStatus::kOk
                                 ? "ok"
                                 : fmt::format("diverged at {:.3f} s", r.result.diverged_at);
      const std::string sat = m.saturation_share ? g3(*m.saturation_share) : "—";
      const std::string chat =
          m.rotor_chattering ? g3(m.rotor_chattering->sum() / 4.0) : std::string("—");
      const std::string l1 = r.result.has_gains ? g3(m.lambda1_max[0]) : "—";
      out_md(fmt::format("| {} | {} | {} | {:.1f} | {} | {} | {} | {} |\n", ctls[i].label, st,
                         g3(steady_rmse_norm(r)), m.max_tilt_deg, sat, chat, l1, cell(r)));
    }
    out_md("\n");
    ++preset_index;
  }
  out_md(
      "Saturated share: the share of samples whose unconstrained rotor thrusts B⁻¹U left "
      "[f_min, f_max]. Rotor chattering: the total variation per second of the actual rotor "
      "thrusts, the mean over the four rotors.\n\n");

  // Which survive, and why.
  auto table = [&](const std::vector<Variant>& vars, const std::vector<RunRecord>& runs) {
    std::string t = "| variant |";
    for (const Ctl& c : ctls) t += fmt::format(" {} |", c.label);
    t += "\n|---|";
    for (std::size_t i = 0; i < nc; ++i) t += "---|";
    t += "\n";
    for (std::size_t v = 0; v < vars.size(); ++v) {
      t += fmt::format("| {} |", vars[v].label);
      for (std::size_t i = 0; i < nc; ++i) t += fmt::format(" {} |", cell(runs[v * nc + i]));
      t += "\n";
    }
    return t + "\n";
  };
  out_md("### Why: one layer at a time\n\n");
  out_md(
      "Each layer removed from `paper-realistic` on its own (the rest kept), then each layer "
      "added on its own to the ideal `paper-deadband` world. Every cell is a run (summaries "
      "under `runs/realistic-without/` and `runs/ideal-plus/`).\n\n");
  out_md("**Removed from paper-realistic:**\n\n" + table(removals(), rem));
  out_md("**Added alone to paper-deadband:**\n\n" + table(additions(), add));

  out_md("### What the runs say\n\n");
  for (std::size_t i = 0; i < nc; ++i) {
    const RunRecord& wind = main[i];
    const RunRecord& real = main[nc + i];
    std::string s = fmt::format("- **{}**: ", ctls[i].label);
    auto state = [](const RunRecord& r) {
      switch (outcome(r)) {
        case Outcome::kTracks:
          return fmt::format("tracks (steady RMSE {:.3g} m)", steady_rmse_norm(r));
        case Outcome::kLoses:
          return fmt::format("flies but loses tracking (steady RMSE {:.3g} m, tilt up to {:.0f}°)",
                             steady_rmse_norm(r), r.result.metrics.max_tilt_deg);
        case Outcome::kDiverges:
          return fmt::format("diverges at t = {:.2f} s ({})", r.result.diverged_at,
                             r.result.reason);
      }
      return std::string();
    };
    s += fmt::format("on paper-wind it {}; on paper-realistic it {}.", state(wind), state(real));
    if (outcome(real) != Outcome::kTracks) {
      std::vector<std::string> fixes, breaks;
      for (std::size_t v = 1; v < removals().size(); ++v) {
        if (outcome(rem[v * nc + i]) == Outcome::kTracks) fixes.push_back(removals()[v].label);
      }
      for (std::size_t v = 1; v < additions().size(); ++v) {
        if (outcome(add[v * nc + i]) != Outcome::kTracks && outcome(add[i]) == Outcome::kTracks) {
          breaks.push_back(additions()[v].label);
        }
      }
      s += fmt::format(
          " Removing one layer restores tracking for: {}. Alone in the ideal world, these break "
          "it: {}.",
          join_labels(fixes), join_labels(breaks));
    }
    if (real.result.has_gains && real.loaded.scenario.controller.type == ControllerType::kAstsmc) {
      s += fmt::format(" Its λ1 (x) reached {:.3g} (the same law in the ideal world: {:.3g}).",
                       real.result.metrics.lambda1_max[0], add[i].result.metrics.lambda1_max[0]);
    }
    out_md(s + "\n");
    res.console.push_back(fmt::format("  realistic {:<24} paper-wind: {:<10} paper-realistic: {}",
                                      ctls[i].label,
                                      outcome(wind) == Outcome::kTracks  ? "tracks"
                                      : outcome(wind) == Outcome::kLoses ? "loses"
                                                                         : "diverges",
                                      outcome(real) == Outcome::kTracks  ? "tracks"
                                      : outcome(real) == Outcome::kLoses ? "loses"
                                                                         : "diverges"));
  }
  out_md("\n");

  // Figures.
  if (!a.no_plots) {
    std::cerr << "reproduce: drawing the realistic-world figures\n";
    std::vector<RunRecord> w(main.begin(), main.begin() + static_cast<std::ptrdiff_t>(nc));
    std::vector<RunRecord> r(main.begin() + static_cast<std::ptrdiff_t>(nc), main.end());
    for (std::size_t i = 0; i < nc; ++i) {
      w[i].label = ctls[i].label;
      r[i].label = ctls[i].label;
    }
    const auto fw = plot_comparison_safe(out, "wind", "paper-wind: every controller", w);
    const auto fr = plot_comparison_safe(out, "realistic", "paper-realistic: every controller", r);
    const RunRecord& db = main[nc + 1];  // paper-realistic, dead band
    const bool drew = plot_runs_parallel(std::vector<const RunRecord*>{&main[1], &db}, a.jobs);
    if (!fw.empty() || !fr.empty()) {
      out_md("Every controller on `paper-wind`, then on `paper-realistic`:\n\n");
      for (const auto* figs : {&fw, &fr}) {
        for (const std::string& s : *figs) out_md(fmt::format("![{}](figures/{}.png)\n", s, s));
        out_md("\n");
      }
    }
    if (drew) {
      out_md(
          "The dead band on `paper-realistic`: the wind it meets, its rotor thrusts against their "
          "limits, the commanded against the delivered wrench, and what its sensors told it:\n\n");
      for (const char* f : {"wind", "rotors", "wrench", "measured", "position", "gains"}) {
        const fs::path p = db.dir / "figures" / (std::string(f) + ".png");
        std::error_code ec;
        if (fs::exists(p, ec)) out_md(fmt::format("![]({})\n", fs::relative(p, out).string()));
      }
      out_md("\n");
    }
  } else {
    out_md("Figures were not drawn (`--no-plots`).\n\n");
  }
  for (const RunRecord& r : main) res.series.push_back(r.dir);
  res.markdown = md;
  return res;
}

}  // namespace quadtwist::app
