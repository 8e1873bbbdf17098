// quadtwist benchmarks — the embeddable law (docs/embedded.md) per step on the host, in float and
// in double (docs/embedded.md):
//   BM_EmbeddedStep{Float,Double}/<type>   embedded::Cascade<T>::compute + advance, replaying the
//                               recorded paper-deadband closed loop of that controller with
//                               the inputs already in T (no Eigen, no virtual call)
#include <benchmark/benchmark.h>

#include <vector>

#include "bench_common.hpp"
#include "quadtwist/embedded/law.hpp"

namespace qt = quadtwist;
namespace qb = quadtwist::bench;
namespace em = quadtwist::embedded;

namespace {

template <class T>
struct Input {
  T x[em::kStateSize];
  em::Reference<T> r;
};

template <class T>
std::vector<Input<T>> inputs(const std::vector<qb::Sample>& traj) {
  std::vector<Input<T>> in(traj.size());
  for (std::size_t k = 0; k < traj.size(); ++k) {
    for (int i = 0; i < em::kStateSize; ++i) in[k].x[i] = static_cast<T>(traj[k].x[i]);
    for (int j = 0; j < 3; ++j) {
      in[k].r.pos[j] = static_cast<T>(traj[k].r.pos[j]);
      in[k].r.vel[j] = static_cast<T>(traj[k].r.vel[j]);
      in[k].r.acc[j] = static_cast<T>(traj[k].r.acc[j]);
    }
    in[k].r.psi = static_cast<T>(traj[k].r.psi);
    in[k].r.dpsi = static_cast<T>(traj[k].r.dpsi);
    in[k].r.ddpsi = static_cast<T>(traj[k].r.ddpsi);
  }
  return in;
}

template <class T>
void BM_EmbeddedStep(benchmark::State& state, qt::ControllerType type) {
  const qt::Scenario sc = qb::scenario(type);
  const std::vector<Input<T>> in = inputs<T>(qb::record(sc));
  em::Cascade<T> law(em::convert<T>(qt::to_embedded(sc.controller)));
  const auto ts = static_cast<T>(sc.sample_time);
  em::Output<T> out;
  std::size_t i = 0;
  for (auto _ : state) {
    law.compute(in[i].x, in[i].r, out);
    law.advance(ts);
    benchmark::DoNotOptimize(out);
    if (++i == in.size()) {  // replay the run from its start: same states as the run
      i = 0;
      law.reset();
    }
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_EmbeddedStepFloat(benchmark::State& state, qt::ControllerType type) {
  BM_EmbeddedStep<float>(state, type);
}
void BM_EmbeddedStepDouble(benchmark::State& state, qt::ControllerType type) {
  BM_EmbeddedStep<double>(state, type);
}

}  // namespace

BENCHMARK_CAPTURE(BM_EmbeddedStepFloat, astsmc, qt::ControllerType::kAstsmc);
BENCHMARK_CAPTURE(BM_EmbeddedStepDouble, astsmc, qt::ControllerType::kAstsmc);
BENCHMARK_CAPTURE(BM_EmbeddedStepFloat, stsmc, qt::ControllerType::kStsmc);
BENCHMARK_CAPTURE(BM_EmbeddedStepDouble, stsmc, qt::ControllerType::kStsmc);
BENCHMARK_CAPTURE(BM_EmbeddedStepFloat, smc, qt::ControllerType::kSmc);
BENCHMARK_CAPTURE(BM_EmbeddedStepDouble, smc, qt::ControllerType::kSmc);
BENCHMARK_CAPTURE(BM_EmbeddedStepFloat, pid, qt::ControllerType::kPid);
BENCHMARK_CAPTURE(BM_EmbeddedStepDouble, pid, qt::ControllerType::kPid);

BENCHMARK_MAIN();
