// quadtwist benchmarks — shared set-up: the paper-deadband scenario per controller type and
// a recorded closed-loop trajectory to replay through the controller and the plant, so the
// micro-benchmarks see the states a real run sees (not one frozen state).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "quadtwist/control/controller.hpp"
#include "quadtwist/io/scenario_io.hpp"
#include "quadtwist/reference/reference.hpp"
#include "quadtwist/sim/scenario.hpp"
#include "quadtwist/sim/simulator.hpp"

namespace quadtwist::bench {

/// The preset every benchmark uses (docs/scenario-reference.md: paper with the Shtessel dead-band
/// fix).
inline constexpr const char* kScenario = "paper-deadband";

/// paper-deadband with `controller.type` and `duration` overridden the way the CLI does it
/// (`--controller TYPE`, `--set duration=...`).
inline Scenario scenario(ControllerType type, double duration = 20.0) {
  std::vector<std::string> sets = {"controller.type=" + std::string(to_string(type))};
  Scenario sc = load_scenario(kScenario, sets).scenario;
  sc.duration = duration;
  return sc;
}

/// One logged sample of a closed-loop run: what compute() and rk4_step() were given.
struct Sample {
  double t = 0.0;
  Vec12 x = Vec12::Zero();
  ReferenceSample r;
  PlantInput input;
};

/// Collects every row of a run (decimation 1) into memory.
class RecordingSink final : public RowSink {
 public:
  RecordingSink(const Scenario& sc, std::vector<Sample>& out) : sc_(sc), out_(out) {}
  void on_row(std::int64_t /*k*/, double t, const Vec12& x, const ControlOutput& c) override {
    Sample s;
    s.t = t;
    s.x = x;
    s.r = evaluate_reference(sc_.reference, t);
    s.input = c.input;
    out_.push_back(s);
  }

 private:
  const Scenario& sc_;
  std::vector<Sample>& out_;
};

/// The whole closed-loop trajectory of `sc` (one Sample per sample k).
inline std::vector<Sample> record(Scenario sc) {
  sc.decimation = 1;
  std::vector<Sample> traj;
  traj.reserve(static_cast<std::size_t>(sc.samples()));
  RecordingSink sink(sc, traj);
  (void)simulate(sc, &sink);
  return traj;
}

}  // namespace quadtwist::bench
