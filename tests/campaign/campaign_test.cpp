// Monte Carlo campaigns, the library (docs/campaigns.md): flight i's draws depend only on
// (campaign seed, i, key path) — not on the other keys, their order or the number of
// flights — and follow the documented Philox counter and formulas; the distributions'
// sample moments; `scale`, `key[j]`, min/max; the flight's scenario; Wilson intervals,
// percentiles and the nearest-key suggestion.
#include "quadtwist/campaign/campaign.hpp"

#include <Random123/philox.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <numbers>
#include <string>
#include <vector>

#include "quadtwist/io/scenario_io.hpp"

namespace quadtwist::campaign {
namespace {

/// A campaign over paper-deadband; `vary` is the block under `vary:` (4-space indented lines).
std::string campaign_text(std::int64_t flights, std::uint64_t seed, const std::string& vary,
                          const std::string& extra = "") {
  return "campaign:\n  base: paper-deadband\n  flights: " + std::to_string(flights) +
         "\n  seed: " + std::to_string(seed) + "\n" + extra + "  vary:\n" + vary;
}

Campaign parse(const std::string& text, bool validate = false,
               const std::vector<std::string>& sets = {}) {
  return parse_campaign(text, "test-campaign.yaml", sets, validate);
}

/// Flight i's drawn values by column name.
std::map<std::string, double> draws_by_name(const Campaign& c, std::int64_t i) {
  const std::vector<std::string> cols = drawn_columns(c);
  const FlightDraw d = draw_flight(c, i);
  EXPECT_EQ(d.values.size(), cols.size());
  std::map<std::string, double> out;
  for (std::size_t k = 0; k < cols.size() && k < d.values.size(); ++k) out[cols[k]] = d.values[k];
  return out;
}

std::uint64_t bits(double v) { return std::bit_cast<std::uint64_t>(v); }

/// An independent evaluation of the documented draw: Random123's Philox4x32-10 under key
/// (seed lo, seed hi) of counter (i lo, i hi, FNV-1a-32(path), element).
std::array<std::uint32_t, 4> reference_words(std::uint64_t seed, std::uint64_t i,
                                             std::uint32_t stream, std::uint32_t element) {
  r123::Philox4x32 g;
  const r123::Philox4x32::key_type k = {
      {static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32)}};
  const r123::Philox4x32::ctr_type c = {
      {static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(i >> 32), stream, element}};
  const auto r = g(c, k);
  return {r[0], r[1], r[2], r[3]};
}

std::uint32_t reference_fnv1a32(const std::string& s) {
  std::uint32_t h = 0x811c9dc5u;
  for (unsigned char ch : s) h = (h ^ ch) * 0x01000193u;
  return h;
}

double u01(std::uint32_t r) { return (static_cast<double>(r) + 0.5) * 0x1p-32; }

const std::string kFourKeys =
    "    vehicle.mass: {uniform: [0.8, 1.2]}\n"
    "    vehicle.inertia: {scale: {uniform: [0.8, 1.2]}}\n"
    "    initial_state.position: {normal: [0, 0.2]}\n"
    "    controller.beta1[2]: {choice: [0.5, 1, 2]}\n";

// --- Independence of the draws ---------------------------------------------------------

TEST(CampaignDraws, OtherKeysBeforeOrAfterLeaveAKeysDrawsUnchanged) {
  const std::string mass = "    vehicle.mass: {normal: [1.0, 0.1], min: 0.6}\n";
  const std::string pos = "    initial_state.position: {uniform: [-0.5, 0.5]}\n";
  const std::string drag = "    vehicle.drag: {lognormal: [-3, 0.5]}\n";
  const std::string beta = "    controller.beta1[4]: {choice: [5, 10, 20]}\n";
  const Campaign alone = parse(campaign_text(200, 7, mass + pos));
  const Campaign before = parse(campaign_text(200, 7, drag + mass + pos));
  const Campaign after = parse(campaign_text(200, 7, mass + pos + drag + beta));
  const Campaign reordered = parse(campaign_text(200, 7, beta + pos + drag + mass));
  for (std::int64_t i = 0; i < 200; ++i) {
    const auto a = draws_by_name(alone, i);
    ASSERT_EQ(a.size(), 4u);  // mass + position[0..2]
    for (const Campaign* other : {&before, &after, &reordered}) {
      const auto b = draws_by_name(*other, i);
      for (const auto& [col, v] : a) {
        ASSERT_TRUE(b.count(col)) << col;
        EXPECT_EQ(bits(v), bits(b.at(col))) << "flight " << i << " " << col;
      }
      // The flight's scenario seed depends on (campaign seed, flight) only.
      EXPECT_EQ(draw_flight(alone, i).seed, draw_flight(*other, i).seed) << "flight " << i;
    }
    // drag and beta1[4] are the same in the two campaigns that have both.
    const auto x = draws_by_name(after, i), y = draws_by_name(reordered, i);
    EXPECT_EQ(bits(x.at("vehicle.drag")), bits(y.at("vehicle.drag")));
    EXPECT_EQ(bits(x.at("controller.beta1[4]")), bits(y.at("controller.beta1[4]")));
  }
  // Columns follow the file order.
  EXPECT_EQ(drawn_columns(reordered),
            (std::vector<std::string>{"controller.beta1[4]", "initial_state.position[0]",
                                      "initial_state.position[1]", "initial_state.position[2]",
                                      "vehicle.drag", "vehicle.mass"}));
}

TEST(CampaignDraws, SameCampaignTwiceGivesTheSameDrawsAndAnotherSeedChangesThem) {
  const Campaign a = parse(campaign_text(100, 7, kFourKeys));
  const Campaign b = parse(campaign_text(100, 7, kFourKeys));
  const Campaign other = parse(campaign_text(100, 8, kFourKeys));
  int same_other = 0, total = 0;
  for (std::int64_t i = 0; i < 100; ++i) {
    const FlightDraw da = draw_flight(a, i), db = draw_flight(b, i), dc = draw_flight(other, i);
    EXPECT_EQ(da.flight, i);
    EXPECT_EQ(da.seed, db.seed);
    ASSERT_EQ(da.values.size(), 8u);  // mass, inertia[0..2], position[0..2], beta1[2]
    for (std::size_t k = 0; k < da.values.size(); ++k) {
      EXPECT_EQ(bits(da.values[k]), bits(db.values[k])) << "flight " << i << " column " << k;
      // choice has 3 values, so a third of them agree by chance; the continuous ones never.
      if (k != 7) {
        ++total;
        same_other += da.values[k] == dc.values[k] ? 1 : 0;
      }
    }
    EXPECT_NE(da.seed, dc.seed) << "flight " << i;
  }
  EXPECT_EQ(same_other, 0) << "of " << total;
  // Flights differ from each other.
  EXPECT_NE(draw_flight(a, 0).seed, draw_flight(a, 1).seed);
  EXPECT_NE(draw_flight(a, 0).values[0], draw_flight(a, 1).values[0]);
}

TEST(CampaignDraws, FlightDrawsDoNotDependOnTheNumberOfFlights) {
  const Campaign few = parse(campaign_text(10, 3, kFourKeys), /*validate=*/true);
  const Campaign many = parse(campaign_text(100000, 3, kFourKeys));
  EXPECT_EQ(few.flights, 10);
  EXPECT_EQ(many.flights, 100000);
  for (std::int64_t i = 0; i < 10; ++i) {
    const FlightDraw a = draw_flight(few, i), b = draw_flight(many, i);
    EXPECT_EQ(a.seed, b.seed);
    ASSERT_EQ(a.values.size(), b.values.size());
    for (std::size_t k = 0; k < a.values.size(); ++k)
      EXPECT_EQ(bits(a.values[k]), bits(b.values[k]));
  }
}

TEST(CampaignDraws, FollowTheDocumentedPhiloxCounterAndFormulas) {
  EXPECT_EQ(path_stream(""), 0x811c9dc5u);
  EXPECT_EQ(path_stream("a"), 0xe40c292cu);
  EXPECT_EQ(path_stream("foobar"), 0xbf9cf968u);
  for (const char* p : {"seed", "vehicle.mass", "controller.beta1[2]"})
    EXPECT_EQ(path_stream(p), reference_fnv1a32(p)) << p;

  const std::uint64_t seed = 0x0123456789abcdefULL;  // both key words matter
  const Campaign c = parse(campaign_text(10, seed,
                                         "    vehicle.mass: {uniform: [0.8, 1.2]}\n"
                                         "    initial_state.position: {normal: [0.1, 0.2]}\n"
                                         "    vehicle.drag: {lognormal: [-3, 0.5]}\n"
                                         "    controller.beta1[2]: {choice: [0.5, 1, 2]}\n"));
  const auto box_muller0 = [](std::uint32_t r0, std::uint32_t r1) {
    return std::sqrt(-2.0 * std::log(u01(r0))) * std::cos(2.0 * std::numbers::pi * u01(r1));
  };
  // Flight indices at and beyond 2^32 use the counter's second word.
  for (const std::uint64_t i : {0ULL, 1ULL, 9ULL, (1ULL << 32) + 3ULL}) {
    const FlightDraw d = draw_flight(c, static_cast<std::int64_t>(i));
    const auto sw = reference_words(seed, i, reference_fnv1a32("seed"), 0);
    EXPECT_EQ(d.seed, static_cast<std::uint64_t>(sw[0]) | (static_cast<std::uint64_t>(sw[1]) << 32))
        << "flight " << i;
    ASSERT_EQ(d.values.size(), 6u);
    const auto wm = reference_words(seed, i, reference_fnv1a32("vehicle.mass"), 0);
    EXPECT_EQ(d.values[0], 0.8 + (1.2 - 0.8) * u01(wm[0])) << "flight " << i;
    for (std::uint32_t j = 0; j < 3; ++j) {
      const auto w = reference_words(seed, i, reference_fnv1a32("initial_state.position"), j);
      EXPECT_NEAR(d.values[1 + j], 0.1 + 0.2 * box_muller0(w[0], w[1]), 1e-15)
          << "flight " << i << " element " << j;
    }
    const auto wd = reference_words(seed, i, reference_fnv1a32("vehicle.drag"), 0);
    EXPECT_NEAR(d.values[4], std::exp(-3.0 + 0.5 * box_muller0(wd[0], wd[1])), 1e-15);
    // key[j]: the stream of the path as written, element word 0.
    const auto wb = reference_words(seed, i, reference_fnv1a32("controller.beta1[2]"), 0);
    const double choices[] = {0.5, 1.0, 2.0};
    EXPECT_EQ(d.values[5], choices[static_cast<int>(u01(wb[0]) * 3.0)]) << "flight " << i;
  }
  EXPECT_NE(draw_flight(c, 3).values[0], draw_flight(c, (1LL << 32) + 3).values[0]);
}

// --- Distributions --------------------------------------------------------------------

constexpr std::int64_t kN = 20000;

struct Moments {
  double mean = 0, var = 0, min = 0, max = 0;
};

Moments moments(const std::vector<double>& v) {
  Moments m;
  double s = 0;
  for (double x : v) s += x;
  m.mean = s / static_cast<double>(v.size());
  double q = 0;
  for (double x : v) q += (x - m.mean) * (x - m.mean);
  m.var = q / static_cast<double>(v.size() - 1);
  m.min = *std::min_element(v.begin(), v.end());
  m.max = *std::max_element(v.begin(), v.end());
  return m;
}

/// Column `col` of flights 0..kN−1.
std::vector<double> column(const Campaign& c, std::size_t col) {
  std::vector<double> v;
  v.reserve(static_cast<std::size_t>(kN));
  for (std::int64_t i = 0; i < kN; ++i) v.push_back(draw_flight(c, i).values.at(col));
  return v;
}

// Bounds below are 5 standard errors of the estimate for kN draws.

TEST(CampaignDistributions, UniformMeanVarianceAndRange) {
  const Campaign c = parse(campaign_text(kN, 11, "    vehicle.mass: {uniform: [2, 5]}\n"));
  const Moments m = moments(column(c, 0));
  const double n = static_cast<double>(kN);
  // mean (a+b)/2, variance (b−a)²/12; Var(s²) ≈ (μ4 − σ⁴)/n with μ4 = (b−a)⁴/80.
  EXPECT_NEAR(m.mean, 3.5, 5 * std::sqrt(0.75 / n));
  EXPECT_NEAR(m.var, 0.75, 5 * std::sqrt((81.0 / 80.0 - 0.75 * 0.75) / n));
  EXPECT_GT(m.min, 2.0);
  EXPECT_LT(m.max, 5.0);
  EXPECT_LT(m.min, 2.0 + 0.01);  // the whole range is reached
  EXPECT_GT(m.max, 5.0 - 0.01);
}

TEST(CampaignDistributions, NormalMeanAndStd) {
  const Campaign c = parse(campaign_text(kN, 12, "    vehicle.mass: {normal: [1.5, 0.1]}\n"));
  const std::vector<double> v = column(c, 0);
  const Moments m = moments(v);
  const double n = static_cast<double>(kN);
  EXPECT_NEAR(m.mean, 1.5, 5 * 0.1 / std::sqrt(n));
  EXPECT_NEAR(std::sqrt(m.var), 0.1, 5 * 0.1 / std::sqrt(2 * n));
  // Shape: the share within one std is Φ(1) − Φ(−1) = 0.6827.
  double within = 0;
  for (double x : v) within += std::abs(x - 1.5) < 0.1 ? 1 : 0;
  EXPECT_NEAR(within / n, 0.682689, 5 * std::sqrt(0.6827 * 0.3173 / n));
}

TEST(CampaignDistributions, LognormalMeanIsExpOfMuPlusHalfSigmaSquared) {
  const double mu = 0.1, sigma = 0.3;
  const Campaign c = parse(campaign_text(kN, 13, "    vehicle.mass: {lognormal: [0.1, 0.3]}\n"));
  const std::vector<double> v = column(c, 0);
  const Moments m = moments(v);
  const double n = static_cast<double>(kN);
  const double mean = std::exp(mu + sigma * sigma / 2);
  const double var = (std::exp(sigma * sigma) - 1) * std::exp(2 * mu + sigma * sigma);
  EXPECT_NEAR(m.mean, mean, 5 * std::sqrt(var / n));
  EXPECT_GT(m.min, 0.0);
  std::vector<double> logs;
  for (double x : v) logs.push_back(std::log(x));
  const Moments l = moments(logs);
  EXPECT_NEAR(l.mean, mu, 5 * sigma / std::sqrt(n));
  EXPECT_NEAR(std::sqrt(l.var), sigma, 5 * sigma / std::sqrt(2 * n));
}

TEST(CampaignDistributions, ChoiceFrequencies) {
  const Campaign c =
      parse(campaign_text(kN, 14, "    reference.omega: {choice: [0.3, 0.5, 0.8, 1.1]}\n"));
  std::map<double, int> count;
  for (double x : column(c, 0)) ++count[x];
  ASSERT_EQ(count.size(), 4u);
  const double n = static_cast<double>(kN);
  for (double v : {0.3, 0.5, 0.8, 1.1}) {
    ASSERT_TRUE(count.count(v)) << v;
    EXPECT_NEAR(count[v] / n, 0.25, 5 * std::sqrt(0.25 * 0.75 / n)) << v;
  }
  // A single choice is a constant.
  const Campaign one = parse(campaign_text(50, 14, "    reference.omega: {choice: [0.7]}\n"));
  for (std::int64_t i = 0; i < 50; ++i) EXPECT_EQ(draw_flight(one, i).values[0], 0.7);
}

TEST(CampaignDistributions, MinAndMaxClamp) {
  const Campaign c =
      parse(campaign_text(kN, 15, "    vehicle.mass: {normal: [1.0, 0.1], min: 0.95, max: 1.1}\n"));
  const Campaign free = parse(campaign_text(kN, 15, "    vehicle.mass: {normal: [1.0, 0.1]}\n"));
  const std::vector<double> v = column(c, 0), f = column(free, 0);
  const double n = static_cast<double>(kN);
  int at_min = 0, at_max = 0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    EXPECT_GE(v[i], 0.95);
    EXPECT_LE(v[i], 1.1);
    // The clamp is the unclamped draw moved to the nearest bound.
    EXPECT_EQ(v[i], std::clamp(f[i], 0.95, 1.1)) << "flight " << i;
    at_min += v[i] == 0.95 ? 1 : 0;
    at_max += v[i] == 1.1 ? 1 : 0;
  }
  // P(n < −0.5) = 0.30854, P(n > 1) = 0.15866.
  EXPECT_NEAR(at_min / n, 0.308538, 5 * std::sqrt(0.3085 * 0.6915 / n));
  EXPECT_NEAR(at_max / n, 0.158655, 5 * std::sqrt(0.1587 * 0.8413 / n));
  // min alone, on a uniform.
  const Campaign lo =
      parse(campaign_text(2000, 15, "    vehicle.mass: {uniform: [0.5, 1.5], min: 1}\n"));
  for (std::int64_t i = 0; i < 2000; ++i) EXPECT_GE(draw_flight(lo, i).values[0], 1.0);
}

TEST(CampaignDistributions, ScaleMultipliesTheBaseValuePerElement) {
  // vehicle.inertia of paper-deadband is (0.005445, 0.005445, 0.01089).
  const double base[3] = {0.005445, 0.005445, 0.01089};
  const Campaign scaled =
      parse(campaign_text(kN, 16, "    vehicle.inertia: {scale: {uniform: [0.8, 1.2]}}\n"));
  const Campaign plain =
      parse(campaign_text(kN, 16, "    vehicle.inertia: {uniform: [0.8, 1.2]}\n"));
  ASSERT_EQ(
      drawn_columns(scaled),
      (std::vector<std::string>{"vehicle.inertia[0]", "vehicle.inertia[1]", "vehicle.inertia[2]"}));
  std::vector<double> f0, f1;
  for (std::int64_t i = 0; i < kN; ++i) {
    const FlightDraw s = draw_flight(scaled, i), p = draw_flight(plain, i);
    for (std::size_t j = 0; j < 3; ++j) {
      // The same factor (same key path), times the base element.
      EXPECT_EQ(s.values[j], p.values[j] * base[j]) << "flight " << i << " element " << j;
      EXPECT_GE(s.values[j], 0.8 * base[j] * (1 - 1e-15));
      EXPECT_LE(s.values[j], 1.2 * base[j] * (1 + 1e-15));
    }
    f0.push_back(p.values[0]);
    f1.push_back(p.values[1]);
  }
  // Elements are drawn independently: the factors of elements 0 and 1 (same base) are
  // uncorrelated, not equal.
  const Moments m0 = moments(f0), m1 = moments(f1);
  double cov = 0;
  for (std::size_t i = 0; i < f0.size(); ++i) cov += (f0[i] - m0.mean) * (f1[i] - m1.mean);
  cov /= static_cast<double>(f0.size() - 1);
  EXPECT_NEAR(cov / std::sqrt(m0.var * m1.var), 0.0, 5 / std::sqrt(static_cast<double>(kN)));
  EXPECT_NEAR(m0.mean, 1.0, 5 * std::sqrt(0.04 / 3 / static_cast<double>(kN)));

  // The base is the base scenario with --set applied.
  const Campaign set2 =
      parse(campaign_text(100, 16, "    vehicle.mass: {scale: {normal: [1, 0.1]}}\n"), false,
            {"vehicle.mass=2"});
  const Campaign set1 =
      parse(campaign_text(100, 16, "    vehicle.mass: {scale: {normal: [1, 0.1]}}\n"));
  for (std::int64_t i = 0; i < 100; ++i)
    EXPECT_EQ(draw_flight(set2, i).values[0], 2 * draw_flight(set1, i).values[0]);

  // With scale, min/max bound the factor (before it multiplies the base value).
  const Campaign clamped =
      parse(campaign_text(2000, 16, "    vehicle.mass: {scale: {uniform: [0.5, 1.5]}, min: 0.9}\n"),
            false, {"vehicle.mass=2"});
  int at_bound = 0;
  for (std::int64_t i = 0; i < 2000; ++i) {
    const double v = draw_flight(clamped, i).values[0];
    EXPECT_GE(v, 1.8);
    at_bound += v == 1.8 ? 1 : 0;
  }
  EXPECT_GT(at_bound, 600);  // P(u < 0.4) = 0.4
}

TEST(CampaignDistributions, ElementKeyVariesOneElementOnly) {
  const Campaign c = parse(campaign_text(200, 17,
                                         "    controller.beta1[2]: {uniform: [3, 4]}\n"
                                         "    controller.beta1[5]: {scale: {uniform: [0.5, 0.6]}}\n"
                                         "    vehicle.mass: {uniform: [0.9, 1.1]}\n"),
                           /*validate=*/true);
  ASSERT_EQ(drawn_columns(c), (std::vector<std::string>{"controller.beta1[2]",
                                                        "controller.beta1[5]", "vehicle.mass"}));
  const Scenario base = parse_scenario(c.base_resolved, "base");  // beta1 (1, 1, 1, 10, 10, 10)
  ASSERT_EQ(base.controller.beta1[5], 10.0);
  for (std::int64_t i = 0; i < 200; ++i) {
    const FlightDraw d = draw_flight(c, i);
    ASSERT_EQ(d.values.size(), 3u);
    EXPECT_GE(d.values[0], 3.0);
    EXPECT_LT(d.values[0], 4.0);
    EXPECT_GE(d.values[1], 5.0);  // 10 × [0.5, 0.6]
    EXPECT_LE(d.values[1], 6.0);
    for (const char* ctl : {"astsmc", "pid"}) {
      const Scenario sc = flight_scenario(c, d, ctl);
      for (int j = 0; j < 6; ++j) {
        const double expected = j == 2   ? d.values[0]
                                : j == 5 ? d.values[1]
                                         : base.controller.beta1[j];
        EXPECT_EQ(sc.controller.beta1[j], expected) << "flight " << i << " element " << j;
      }
      EXPECT_EQ(sc.vehicle.mass, d.values[2]);
      EXPECT_EQ(sc.seed, d.seed);
      EXPECT_EQ(std::string(to_string(sc.controller.type)), ctl);
      EXPECT_EQ(sc.vehicle.inertia, base.vehicle.inertia);  // not varied
    }
  }
}

TEST(CampaignDistributions, FlightScenarioCarriesEveryDrawExactly) {
  const Campaign c = parse(campaign_text(50, 18, kFourKeys), /*validate=*/true, {"duration=3"});
  EXPECT_EQ(c.duration, 3.0);
  for (std::int64_t i = 0; i < 50; ++i) {
    const FlightDraw d = draw_flight(c, i);
    const Scenario a = flight_scenario(c, d, "astsmc"), p = flight_scenario(c, d, "pid");
    EXPECT_EQ(a.vehicle.mass, d.values[0]);
    for (int j = 0; j < 3; ++j) {
      EXPECT_EQ(a.vehicle.inertia[j], d.values[static_cast<std::size_t>(1 + j)]);
      EXPECT_EQ(a.initial_state.position[j], d.values[static_cast<std::size_t>(4 + j)]);
    }
    EXPECT_EQ(a.controller.beta1[2], d.values[7]);
    EXPECT_EQ(a.duration, 3.0);  // the sets apply
    // Common random numbers: every controller flies the same draws and seed.
    EXPECT_EQ(p.vehicle.mass, a.vehicle.mass);
    EXPECT_EQ(p.vehicle.inertia, a.vehicle.inertia);
    EXPECT_EQ(p.initial_state.position, a.initial_state.position);
    EXPECT_EQ(p.seed, a.seed);
    EXPECT_EQ(a.seed, d.seed);
  }
}

// --- Bad input at the library level ------------------------------------------------------

std::string error_key(const std::string& text, bool validate = true) {
  try {
    (void)parse(text, validate);
  } catch (const InputError& e) {
    return e.key();
  }
  return "<no error>";
}

TEST(CampaignParse, BadInputNamesTheKey) {
  EXPECT_EQ(error_key(campaign_text(5, 1, "    vehicle.mass: {gaussian: [1, 0.1]}\n")),
            "campaign.vary.vehicle.mass.gaussian");
  EXPECT_EQ(error_key(campaign_text(5, 1, "    vehicle.mass: {uniform: [1, 1]}\n")),
            "campaign.vary.vehicle.mass.uniform");
  EXPECT_EQ(error_key(campaign_text(5, 1, "    vehicle.mass: {normal: [1, -0.5]}\n")),
            "campaign.vary.vehicle.mass.normal[1]");
  EXPECT_EQ(error_key(campaign_text(5, 1, "    vehicle.mas: {normal: [1, 0.1]}\n")),
            "campaign.vary.vehicle.mas");
  EXPECT_EQ(error_key(campaign_text(0, 1, "    vehicle.mass: {normal: [1, 0.1]}\n")),
            "campaign.flights");
  EXPECT_EQ(error_key(campaign_text(5, 1, "    vehicle.inertia[3]: {uniform: [0, 1]}\n")),
            "campaign.vary.vehicle.inertia[3]");
  EXPECT_EQ(error_key(campaign_text(5, 1,
                                    "    vehicle.inertia: {uniform: [0, 1]}\n"
                                    "    vehicle.inertia[1]: {uniform: [0, 1]}\n")),
            "campaign.vary.vehicle.inertia[1]");
  // A drawn value that fails validation names the scenario key (and the flight, in words).
  const std::string bad = campaign_text(50, 1, "    vehicle.mass: {normal: [0, 1]}\n");
  EXPECT_EQ(error_key(bad), "vehicle.mass");
  EXPECT_EQ(error_key(bad, /*validate=*/false), "<no error>");
}

// --- Statistics -----------------------------------------------------------------------

TEST(CampaignStats, WilsonIntervalKnownValues) {
  struct Case {
    std::int64_t k, n;
    double low, high;
  };
  // Rounded published values, and the formula's values to 1e-6 (computed independently).
  for (const Case& c : {Case{0, 10, 0.0, 0.2775}, Case{5, 10, 0.2366, 0.7634},
                        Case{81, 263, 0.2553, 0.3662}, Case{10, 10, 0.7225, 1.0}}) {
    const Interval w = wilson_interval(c.k, c.n);
    EXPECT_NEAR(w.low, c.low, 5e-5) << c.k << "/" << c.n;
    EXPECT_NEAR(w.high, c.high, 5e-5) << c.k << "/" << c.n;
  }
  for (const Case& c :
       {Case{0, 10, 0.0, 0.277533}, Case{5, 10, 0.236593, 0.763407},
        Case{81, 263, 0.255289, 0.366210}, Case{1, 200, 0.000883, 0.027774},
        Case{199, 200, 0.972226, 0.999117}, Case{0, 1, 0.0, 0.793451}, Case{1, 1, 0.206549, 1.0}}) {
    const Interval w = wilson_interval(c.k, c.n);
    EXPECT_NEAR(w.low, c.low, 1e-6) << c.k << "/" << c.n;
    EXPECT_NEAR(w.high, c.high, 1e-6) << c.k << "/" << c.n;
  }
  // Within [0, 1] and symmetric: low(k, n) = 1 − high(n − k, n).
  for (std::int64_t n : {1, 7, 50, 1000}) {
    for (std::int64_t k = 0; k <= n; k += std::max<std::int64_t>(1, n / 10)) {
      const Interval a = wilson_interval(k, n), b = wilson_interval(n - k, n);
      EXPECT_GE(a.low, 0.0);
      EXPECT_LE(a.high, 1.0);
      EXPECT_LT(a.low, a.high);
      // (to rounding: 0/n gives a low of ~1e-17, not exactly 0)
      EXPECT_LE(a.low, static_cast<double>(k) / n + 1e-15);
      EXPECT_GE(a.high, static_cast<double>(k) / n - 1e-15);
      EXPECT_NEAR(a.low, 1.0 - b.high, 1e-12) << k << "/" << n;
    }
  }
}

TEST(CampaignStats, PercentileSortedInterpolatesBetweenOrderStatistics) {
  EXPECT_TRUE(std::isnan(percentile_sorted({}, 0.5)));
  EXPECT_EQ(percentile_sorted({5}, 0.0), 5);
  EXPECT_EQ(percentile_sorted({5}, 0.95), 5);
  EXPECT_EQ(percentile_sorted({5}, 1.0), 5);
  const std::vector<double> four = {1, 2, 3, 4};
  EXPECT_EQ(percentile_sorted(four, 0.0), 1);
  EXPECT_EQ(percentile_sorted(four, 0.5), 2.5);
  EXPECT_EQ(percentile_sorted(four, 1.0), 4);
  EXPECT_NEAR(percentile_sorted(four, 0.95), 3.85, 1e-12);  // h = 2.85
  const std::vector<double> five = {10, 20, 30, 40, 50};
  EXPECT_EQ(percentile_sorted(five, 0.5), 30);  // the middle one
  EXPECT_EQ(percentile_sorted(five, 0.25), 20);
  EXPECT_NEAR(percentile_sorted(five, 0.3), 22, 1e-12);
  EXPECT_NEAR(percentile_sorted(five, 0.95), 48, 1e-12);
  EXPECT_EQ(percentile_sorted({-1, -1, 7}, 0.5), -1);
}

TEST(CampaignStats, NearestSuggestsACloseKeyOrNothing) {
  const std::vector<std::string> keys = {"vehicle.mass", "vehicle.drag", "vehicle.inertia",
                                         "controller.beta1"};
  EXPECT_EQ(nearest("vehicle.mas", keys), "vehicle.mass");
  EXPECT_EQ(nearest("vehicle.inertai", keys), "vehicle.inertia");
  EXPECT_EQ(nearest("controller.beta", keys), "controller.beta1");
  EXPECT_EQ(nearest("wind.turbulence.intensity", keys), "");
  EXPECT_EQ(nearest("x", {}), "");
}

}  // namespace
}  // namespace quadtwist::campaign
