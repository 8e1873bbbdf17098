// quadtwist — the batched kernel prototype against `simulate`
// (docs/performance.md#a-batched-kernel-measured): the scalar-math lanes of every ISA this CPU has
// give each flight the bits of `simulate` (final state, samples run, Σ ‖e_p‖²), with 11 flights
// (not a multiple of 2, 4 or 8 lanes) of different masses and start positions, one of them
// diverging early; the xsimd lanes stay within 1e-6 m.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

#include "batch_flights.hpp"
#include "quadtwist/io/scenario_io.hpp"

namespace qt = quadtwist;
namespace qb = quadtwist::batch;

namespace {

/// `quadtwist run paper-deadband --controller stsmc --set vehicle.mass=M --set
/// initial_state.position=[x, y, z] --set duration=D` as a Scenario.
qt::Scenario flight(double mass, double x, double y, double z, double duration = 5.0,
                    const std::string& extra = {}) {
  auto num = [](double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return std::string(buf);
  };
  std::vector<std::string> sets = {
      "controller.type=stsmc", "vehicle.mass=" + num(mass),
      "initial_state.position=[" + num(x) + ", " + num(y) + ", " + num(z) + "]",
      "duration=" + num(duration)};
  if (!extra.empty()) sets.push_back(extra);
  return qt::load_scenario("paper-deadband", sets).scenario;
}

/// 11 flights; flight 5 has an absurd mass (1 g against the controller's 1 kg model) and
/// leaves the 1e3 m bound early; flight 3's controller believes 1.3 kg (its thrust floor follows
/// its model).
std::vector<qt::Scenario> flights() {
  std::vector<qt::Scenario> f;
  const double masses[11] = {0.8, 0.9, 1.0, 1.1, 1.2, 1e-3, 0.85, 0.95, 1.05, 1.15, 1.25};
  for (int i = 0; i < 11; ++i) {
    const char* model = i == 3   ? "controller.model.mass=1.3"
                        : i == 5 ? "controller.model.mass=1"
                                 : "";
    f.push_back(flight(masses[i], 0.1 * i, -0.05 * i, 0.2 * (i % 3), 5.0, model));
  }
  return f;
}

struct Reference {
  std::vector<qt::Scenario> scenarios = flights();
  std::vector<qb::LaneResult> scalar;
  Reference() {
    for (const qt::Scenario& sc : scenarios) scalar.push_back(qb::fly_scalar(sc));
  }
};

const Reference& reference() {
  static const Reference r;
  return r;
}

}  // namespace

TEST(BatchKernel, TheFlightsCoverAnEarlyStop) {
  const Reference& r = reference();
  const std::int64_t n = r.scenarios[0].samples();
  for (std::size_t i = 0; i < r.scalar.size(); ++i) {
    if (i == 5) {
      EXPECT_TRUE(r.scalar[i].diverged);
      EXPECT_LT(r.scalar[i].samples_run, n / 2);
    } else {
      EXPECT_FALSE(r.scalar[i].diverged) << "flight " << i;
      EXPECT_EQ(r.scalar[i].samples_run, n) << "flight " << i;
    }
  }
}

TEST(BatchKernel, ScalarMathLanesAreSimulateBitForBit) {
  const Reference& r = reference();
  const qb::Batch b = qb::make_batch(r.scenarios);
  int isas = 0;
  for (qb::Isa isa : qb::kIsas) {
    if (!qb::supported(isa)) {
      std::cout << "[ skipped  ] " << qb::name(isa) << ": not supported by this CPU\n";
      continue;
    }
    ++isas;
    const std::vector<qb::LaneResult> got = qb::fly(b, isa, qb::Math::kScalar);
    ASSERT_EQ(got.size(), r.scalar.size());
    for (std::size_t i = 0; i < got.size(); ++i) {
      const qb::LaneResult& want = r.scalar[i];
      SCOPED_TRACE(std::string(qb::name(isa)) + " flight " + std::to_string(i));
      EXPECT_EQ(std::memcmp(got[i].final_state, want.final_state, sizeof want.final_state), 0);
      EXPECT_EQ(got[i].samples_run, want.samples_run);
      EXPECT_EQ(std::memcmp(&got[i].sq_pos_error, &want.sq_pos_error, sizeof(double)), 0);
      EXPECT_EQ(got[i].diverged, want.diverged);
    }
  }
  EXPECT_GE(isas, 1);  // SSE2 is the x86-64 baseline
}

TEST(BatchKernel, XsimdLanesAreClose) {
  const Reference& r = reference();
  const qb::Batch b = qb::make_batch(r.scenarios);
  for (qb::Isa isa : qb::kIsas) {
    if (!qb::supported(isa)) continue;
    const std::vector<qb::LaneResult> got = qb::fly(b, isa, qb::Math::kXsimd);
    double max_dev = 0.0, max_state_dev = 0.0;
    for (std::size_t i = 0; i < got.size(); ++i) {
      const qb::LaneResult& want = r.scalar[i];
      SCOPED_TRACE(std::string(qb::name(isa)) + " flight " + std::to_string(i));
      EXPECT_EQ(got[i].diverged, want.diverged);
      if (want.diverged) continue;  // past the bound the flights separate
      EXPECT_EQ(got[i].samples_run, want.samples_run);
      for (int j = 0; j < 3; ++j) {
        const double dev = std::abs(got[i].final_state[j] - want.final_state[j]);
        EXPECT_LE(dev, 1e-6);
        max_dev = std::max(max_dev, dev);
      }
      for (int j = 0; j < 12; ++j) {
        max_state_dev =
            std::max(max_state_dev, std::abs(got[i].final_state[j] - want.final_state[j]));
      }
    }
    std::cout << "xsimd " << qb::name(isa) << ": max |final position - simulate| = " << max_dev
              << " m, max over the 12 states " << max_state_dev << '\n';
    RecordProperty(std::string("max_position_deviation_") + std::string(qb::name(isa)),
                   std::to_string(max_dev));
  }
}

TEST(BatchKernel, RejectsWhatItDoesNotFly) {
  std::vector<qt::Scenario> f = {flight(1.0, 0, 0, 0, 0.1)};
  f[0].controller.type = qt::ControllerType::kAstsmc;
  EXPECT_THROW((void)qb::make_batch(f), qt::InputError);
  f = {qt::load_scenario("paper-wind", {"controller.type=stsmc"}).scenario};
  EXPECT_THROW((void)qb::make_batch(f), qt::InputError);
  f = {flight(1.0, 0, 0, 0, 0.1), flight(1.0, 0, 0, 0, 0.2)};  // different durations
  EXPECT_THROW((void)qb::make_batch(f), qt::InputError);
}
