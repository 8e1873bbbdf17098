// quadtwist — flying a campaign (study/campaign_run.hpp).
#include "quadtwist/study/campaign_run.hpp"

#include <mutex>
#include <optional>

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

void fly_units(const CampaignPlan& plan, const std::vector<std::int64_t>& units,
               const FlyOptions& o, const RecordDone& done) {
  const campaign::Campaign& c = plan.campaign();
  std::mutex m;
  TimeInputsCache inputs;  // the reference and disturbance the flights share, tabulated once
  parallel_for(units.size(), o.jobs, [&](std::size_t t) {
    const std::int64_t i = units[t];
    const campaign::FlightDraw d = plan.draw(i);
    for (const std::string& ctl : c.controllers) {
      if (o.stop != nullptr && o.stop->load()) return;
      if (o.skip != nullptr && o.skip->count({i, ctl}) > 0) continue;
      const campaign::FlightRecord r = campaign::fly(c, d, ctl, &inputs);
      std::lock_guard lock(m);
      if (done) done(r);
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
  parallel_for(units, jobs, [&](std::size_t u) {
    const campaign::FlightDraw d = plan.draw(static_cast<std::int64_t>(u));
    for (std::size_t k = 0; k < nc; ++k) {
      out[u * nc + k] = campaign::fly(c, d, c.controllers[k], &inputs);
      if (progress) {
        std::lock_guard lock(m);
        progress(++finished, n);
      }
    }
  });
  return out;
}

}  // namespace quadtwist::study
