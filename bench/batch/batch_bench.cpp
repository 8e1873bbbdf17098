// quadtwist — the batched kernel prototype against flying the flights one after another
// (docs/performance.md#a-batched-kernel-measured). 16 flights of paper-deadband, stsmc, 20 s,
// masses 0.85…1.225 kg and start positions spread over a metre:
//   BM_Scalar               simulate(sc) of the 16 flights in turn
//   BM_Batch/<isa>/<math>   the 16 flights in lanes (every ISA this CPU has, math scalar or xsimd)
// Counters: flights_per_s and samples_per_s (flight-samples), CPU time.
// Two plain modes instead of the benchmarks:
//   --compare                 per variant: bit-identical to simulate? max |ΔP| and |ΔX| at 20 s
//   --profile VARIANT D       fly the 16 flights of D s once (VARIANT: scalar or ISA/MATH), for
//                             callgrind: (Ir(22 s) − Ir(2 s)) / (16 · 20 000) per flight-sample
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "batch_flights.hpp"
#include "quadtwist/io/scenario_io.hpp"
#include "quadtwist/sim/simulator.hpp"

namespace qt = quadtwist;
namespace qb = quadtwist::batch;

namespace {

constexpr int kFlights = 16;

std::string num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

/// Flight i: `--controller stsmc --set vehicle.mass=… --set initial_state.position=[…]`.
std::vector<qt::Scenario> flights(double duration = 20.0) {
  std::vector<qt::Scenario> f;
  for (int i = 0; i < kFlights; ++i) {
    const double mass = 0.85 + 0.025 * i;
    std::string pos = "[";  // (no operator+ chain: GCC 12's -Wrestrict false positive)
    pos.append(num(0.06 * i)).append(", ").append(num(-0.04 * i)).append(", ");
    pos.append(num(0.1 * (i % 4))).append("]");
    f.push_back(qt::load_scenario("paper-deadband",
                                  {"controller.type=stsmc", "vehicle.mass=" + num(mass),
                                   "initial_state.position=" + pos, "duration=" + num(duration)})
                    .scenario);
  }
  return f;
}

void set_counters(benchmark::State& state, std::int64_t samples) {
  const double it = static_cast<double>(state.iterations());
  state.counters["flights_per_s"] = benchmark::Counter(it * kFlights, benchmark::Counter::kIsRate);
  state.counters["samples_per_s"] =
      benchmark::Counter(it * static_cast<double>(samples), benchmark::Counter::kIsRate);
}

void BM_Scalar(benchmark::State& state) {
  const std::vector<qt::Scenario> f = flights();
  std::int64_t samples = 0;
  for (auto _ : state) {
    samples = 0;
    for (const qt::Scenario& sc : f) {
      const qt::RunResult r = qt::simulate(sc);
      samples += r.samples_run;
      benchmark::DoNotOptimize(r.final_state);
    }
  }
  set_counters(state, samples);
}

void BM_Batch(benchmark::State& state, qb::Isa isa, qb::Math m) {
  const qb::Batch b = qb::make_batch(flights());
  std::int64_t samples = 0;
  for (auto _ : state) {
    const std::vector<qb::LaneResult> r = qb::fly(b, isa, m);
    samples = 0;
    for (const qb::LaneResult& l : r) samples += l.samples_run;
    benchmark::DoNotOptimize(r.data());
  }
  set_counters(state, samples);
}

/// --compare: every variant against simulate on the 16 flights of 20 s.
int compare() {
  const std::vector<qt::Scenario> f = flights();
  std::vector<qb::LaneResult> want;
  for (const qt::Scenario& sc : f) want.push_back(qb::fly_scalar(sc));
  const qb::Batch b = qb::make_batch(f);
  for (qb::Isa isa : qb::kIsas) {
    if (!qb::supported(isa)) continue;
    for (qb::Math m : {qb::Math::kScalar, qb::Math::kXsimd}) {
      const std::vector<qb::LaneResult> got = qb::fly(b, isa, m);
      bool same = true;
      double dp = 0.0, dx = 0.0;
      for (std::size_t i = 0; i < got.size(); ++i) {
        same =
            same &&
            std::memcmp(got[i].final_state, want[i].final_state, sizeof want[i].final_state) == 0 &&
            got[i].samples_run == want[i].samples_run &&
            std::memcmp(&got[i].sq_pos_error, &want[i].sq_pos_error, sizeof(double)) == 0;
        for (int j = 0; j < 12; ++j) {
          const double d = std::abs(got[i].final_state[j] - want[i].final_state[j]);
          if (j < 3) dp = std::max(dp, d);
          dx = std::max(dx, d);
        }
      }
      std::printf("%s/%s: bit-identical %s, max |dP| %.3g m, max |dX| %.3g\n",
                  std::string(qb::name(isa)).c_str(), std::string(qb::name(m)).c_str(),
                  same ? "yes" : "no", dp, dx);
    }
  }
  return 0;
}

/// --profile VARIANT D: one pass over the 16 flights.
int profile(const std::string& variant, double duration) {
  const std::vector<qt::Scenario> f = flights(duration);
  double sink = 0.0;
  if (variant == "scalar") {
    for (const qt::Scenario& sc : f) sink += qt::simulate(sc).final_state[0];
  } else {
    const qb::Batch b = qb::make_batch(f);
    for (qb::Isa isa : qb::kIsas) {
      for (qb::Math m : {qb::Math::kScalar, qb::Math::kXsimd}) {
        std::string n(qb::name(isa));
        n.append("/").append(qb::name(m));
        if (n != variant) continue;
        if (!qb::supported(isa)) {
          std::fprintf(stderr, "%s: not supported by this CPU\n", n.c_str());
          return 1;
        }
        for (const qb::LaneResult& l : qb::fly(b, isa, m)) sink += l.final_state[0];
        std::printf("%.17g\n", sink);
        return 0;
      }
    }
    std::fprintf(stderr, "unknown variant %s\n", variant.c_str());
    return 1;
  }
  std::printf("%.17g\n", sink);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc >= 2 && std::string(argv[1]) == "--compare") return compare();
  if (argc >= 4 && std::string(argv[1]) == "--profile") return profile(argv[2], std::stod(argv[3]));
  benchmark::RegisterBenchmark("BM_Scalar", BM_Scalar)->Unit(benchmark::kMillisecond);
  for (qb::Isa isa : qb::kIsas) {
    if (!qb::supported(isa)) {
      std::fprintf(stderr, "batch: %s not supported by this CPU, skipped\n",
                   std::string(qb::name(isa)).c_str());
      continue;
    }
    for (qb::Math m : {qb::Math::kScalar, qb::Math::kXsimd}) {
      std::string n = "BM_Batch/";
      n.append(qb::name(isa)).append("/").append(qb::name(m));
      benchmark::RegisterBenchmark(n.c_str(), BM_Batch, isa, m)->Unit(benchmark::kMillisecond);
    }
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
