// quadtwist — flying a campaign (study/campaign_run.hpp).
#include "quadtwist/study/campaign_run.hpp"

#include <mutex>
#include <optional>

#include "quadtwist/batch/lanes.hpp"
#include "quadtwist/io/scenario_io.hpp"
#include "quadtwist/sim/time_inputs.hpp"
#include "quadtwist/study/executor.hpp"

namespace quadtwist::study {

CampaignPlan::CampaignPlan(const campaign::Campaign& c)
    : c_(&c), points_(campaign::sweep_points(c)) {}

std::int64_t CampaignPlan::units() const noexcept {
  return static_cast<std::int64_t>(points_.size()) * c_->flights;
}

campaign::FlightDraw CampaignPlan::draw(std::int64_t u) const {
  return campaign::draw_flight(*c_, u % c_->flights,
                               points_[static_cast<std::size_t>(u / c_->flights)]);
}

std::int64_t CampaignPlan::unit_of(const campaign::FlightRecord& r) const noexcept {
  const campaign::Campaign& c = *c_;
  if (r.flight < 0 || r.flight >= c.flights) return -1;
  if (r.sweep < 0) return c.sweeps.empty() ? r.flight : -1;
  if (r.sweep >= static_cast<int>(c.sweeps.size()) || r.sweep_index < 0 ||
      r.sweep_index >= static_cast<int>(c.sweeps[static_cast<std::size_t>(r.sweep)].values.size()))
    return -1;
  std::int64_t p = 0;
  for (int s = 0; s < r.sweep; ++s)
    p += static_cast<std::int64_t>(c.sweeps[static_cast<std::size_t>(s)].values.size());
  return (p + r.sweep_index) * c.flights + r.flight;
}

void validate_units(const CampaignPlan& plan, int jobs) {
  const std::int64_t units = plan.units();
  std::atomic<std::int64_t> first_bad{units};
  std::mutex m;
  std::optional<InputError> err;
  parallel_for(static_cast<std::size_t>(units), jobs, [&](std::size_t k) {
    const auto i = static_cast<std::int64_t>(k);
    if (i > first_bad.load()) return;
    try {
      (void)campaign::flight_scenario(plan.campaign(), plan.draw(i),
                                      plan.campaign().controllers[0]);
    } catch (const InputError& e) {
      std::lock_guard lock(m);
      if (i < first_bad.load()) {
        first_bad = i;
        err.emplace(e);
      }
    }
  });
  if (err) throw *err;
}

namespace {

/// [begin, end) ranges of `units` of at most `width` consecutive unit numbers each: the flights a
/// task flies together (in lanes where they can share a group, campaign::fly_lanes).
std::vector<std::pair<std::size_t, std::size_t>> chunks_of(const std::vector<std::int64_t>& units,
                                                           std::size_t width) {
  std::vector<std::pair<std::size_t, std::size_t>> out;
  for (std::size_t a = 0; a < units.size();) {
    std::size_t b = a + 1;
    while (b < units.size() && b - a < width && units[b] == units[b - 1] + 1) ++b;
    out.emplace_back(a, b);
    a = b;
  }
  return out;
}

std::size_t lane_chunk(bool lanes) {
  return lanes ? static_cast<std::size_t>(batch::lane_width()) : 1;
}

}  // namespace

void fly_units(const CampaignPlan& plan, const std::vector<std::int64_t>& units,
               const FlyOptions& o, const RecordDone& done) {
  const campaign::Campaign& c = plan.campaign();
  std::mutex m;
  TimeInputsCache inputs;  // the reference and disturbance the flights share, tabulated once
  const auto chunks = chunks_of(units, lane_chunk(o.lanes));
  parallel_for(chunks.size(), o.jobs, [&](std::size_t t) {
    const auto [begin, end] = chunks[t];
    std::vector<campaign::FlightDraw> all;
    for (std::size_t u = begin; u < end; ++u) all.push_back(plan.draw(units[u]));
    for (const std::string& ctl : c.controllers) {
      if (o.stop != nullptr && o.stop->load()) return;
      std::vector<campaign::FlightDraw> draws;
      for (std::size_t u = begin; u < end; ++u) {
        if (o.skip != nullptr && o.skip->count({units[u], ctl}) > 0) continue;
        draws.push_back(all[u - begin]);
      }
      const std::vector<campaign::FlightRecord> rs = campaign::fly_lanes(c, draws, ctl, &inputs);
      std::lock_guard lock(m);
      if (done) {
        for (const campaign::FlightRecord& r : rs) done(r);
      }
    }
  });
}

std::vector<campaign::FlightRecord> run_campaign_in_memory(const campaign::Campaign& c, int jobs,
                                                           const CampaignProgress& progress) {
  const CampaignPlan plan(c);
  const std::size_t nc = c.controllers.size();
  const auto units = static_cast<std::size_t>(plan.units());
  const std::size_t n = units * nc;
  std::vector<campaign::FlightRecord> out(n);
  std::mutex m;
  std::size_t finished = 0;
  TimeInputsCache inputs;
  std::vector<std::int64_t> all(units);
  for (std::size_t u = 0; u < units; ++u) all[u] = static_cast<std::int64_t>(u);
  const auto chunks = chunks_of(all, lane_chunk(true));
  parallel_for(chunks.size(), jobs, [&](std::size_t t) {
    const auto [begin, end] = chunks[t];
    std::vector<campaign::FlightDraw> draws;
    for (std::size_t u = begin; u < end; ++u) draws.push_back(plan.draw(all[u]));
    for (std::size_t k = 0; k < nc; ++k) {
      const std::vector<campaign::FlightRecord> rs =
          campaign::fly_lanes(c, draws, c.controllers[k], &inputs);
      for (std::size_t u = begin; u < end; ++u) out[u * nc + k] = rs[u - begin];
      if (progress) {
        std::lock_guard lock(m);
        for (std::size_t u = begin; u < end; ++u) progress(++finished, n);
      }
    }
  });
  return out;
}

}  // namespace quadtwist::study
