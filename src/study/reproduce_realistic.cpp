// quadtwist — `reproduce`, section 7: the realistic world, its runs and their outcomes
// (study/reproduce_realistic.hpp; docs/realistic-world.md).
#include "quadtwist/study/reproduce_realistic.hpp"

#include <fmt/format.h>

#include <string>
#include <vector>

namespace quadtwist::study {

namespace fs = std::filesystem;

namespace {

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

RunRecord make(const std::string& preset, const std::vector<std::string>& user_sets,
               const std::vector<std::string>& variant_sets, const RealisticController& c,
               const fs::path& dir, const std::string& label) {
  RunRecord r;
  r.loaded = load_scenario(preset, cat(cat(user_sets, variant_sets), c.sets));
  r.label = label;
  r.colour_key = c.key == "astsmc-deadband" ? "astsmc-deadband" : "";
  r.scenario = preset;
  r.dir = dir;
  return r;
}

}  // namespace

const std::vector<RealisticController>& realistic_controllers() {
  static const std::vector<RealisticController> k = {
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

const std::vector<RealisticVariant>& realistic_removals() {
  static const std::vector<RealisticVariant> k = {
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

const std::vector<RealisticVariant>& realistic_additions() {
  static const std::vector<RealisticVariant> k = {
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

RealisticOutcome realistic_outcome(const RunRecord& r) {
  if (r.result.status != RunStatus::kOk) return RealisticOutcome::kDiverges;
  const double e = steady_rmse_norm(r);
  return e <= kRealisticRmseBound && r.result.metrics.max_tilt_deg <= kRealisticTiltBound
             ? RealisticOutcome::kTracks
             : RealisticOutcome::kLoses;
}

RealisticRuns realistic_plan(const ReproduceOptions& o) {
  RealisticRuns res;
  res.controllers = realistic_controllers();
  res.removals = realistic_removals();
  res.additions = realistic_additions();
  const fs::path& out = o.out;
  // Main runs, with time series (their figures are shown).
  for (const char* preset : {"paper-wind", "paper-realistic"}) {
    for (const RealisticController& c : res.controllers) {
      res.main.push_back(make(preset, o.sets, {}, c, out / "runs" / preset / c.key,
                              fmt::format("{} · {}", preset, c.label)));
    }
  }
  // Ablations: summaries only.
  for (const RealisticVariant& v : res.removals) {
    for (const RealisticController& c : res.controllers) {
      res.removed.push_back(make(v.preset, o.sets, v.sets, c,
                                 out / "runs" / "realistic-without" / v.key / c.key,
                                 fmt::format("without {} · {}", v.key, c.key)));
    }
  }
  for (const RealisticVariant& v : res.additions) {
    for (const RealisticController& c : res.controllers) {
      res.added.push_back(make(v.preset, o.sets, v.sets, c,
                               out / "runs" / "ideal-plus" / v.key / c.key,
                               fmt::format("plus {} · {}", v.key, c.key)));
    }
  }
  return res;
}

RealisticRuns run_realistic(const ReproduceOptions& o, const LogFn& log) {
  RealisticRuns res = realistic_plan(o);
  log(fmt::format("reproduce: the realistic world, {} runs and {} ablation runs", res.main.size(),
                  res.removed.size() + res.added.size()));
  auto run = [&](std::vector<RunRecord>& runs, bool timeseries) {
    // The CSVs thinned as they are written, the series kept for the figures
    // (docs/figures.md#from-memory).
    RunOptions ro;
    ro.timeseries = timeseries;
    ro.every = o.full ? 1 : o.timeseries_every;
    ro.keep_series = timeseries && o.plots;
    run_all(runs, ro, o.jobs, [&](const RunRecord& r, std::size_t n) {
      log(fmt::format("  [{}/{}] {:<28} {}", n, runs.size(), r.label,
                      r.result.status == RunStatus::kOk
                          ? std::string("ok")
                          : fmt::format("diverged at t = {:.3f} s", r.result.diverged_at)));
    });
  };
  run(res.main, true);
  run(res.removed, false);
  run(res.added, false);
  return res;
}

}  // namespace quadtwist::study
