// quadtwist — flying a campaign (docs/campaigns.md): the work is (sweep point, flight,
// controller); a *unit* is one (sweep point, flight), u = point·flights + flight (u = flight
// without sweeps), and each unit is flown by every controller with the same draws. Flights
// run on the experiment layer's executor (study/executor.hpp); results never depend on
// `jobs` or on the order in which flights finish. Processes (MPI ranks), the append-only
// record of finished flights and signals are the caller's (the CLI's `campaign`).
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "quadtwist/campaign/campaign.hpp"
#include "quadtwist/campaign/flight.hpp"

namespace quadtwist::study {

/// The units of a campaign. Keeps a reference to the campaign: it must outlive the plan.
class CampaignPlan {
 public:
  explicit CampaignPlan(const campaign::Campaign& c);
  [[nodiscard]] const campaign::Campaign& campaign() const noexcept { return *c_; }
  /// Sweep points × flights.
  [[nodiscard]] std::int64_t units() const noexcept;
  /// The sweep points, in order ({(−1, −1)} without sweeps).
  [[nodiscard]] const std::vector<campaign::SweepPoint>& points() const noexcept { return points_; }
  /// Unit u's draws: flight u mod flights at point u div flights.
  [[nodiscard]] campaign::FlightDraw draw(std::int64_t u) const;
  /// The unit of a record, −1 when the record is not one of this campaign's (a stale
  /// record of a resumed campaign).
  [[nodiscard]] std::int64_t unit_of(const campaign::FlightRecord& r) const noexcept;

 private:
  const campaign::Campaign* c_;
  std::vector<campaign::SweepPoint> points_;
};

/// Validates every unit's scenario before any flight starts; throws the InputError of the
/// first bad unit (by index), whatever `jobs`.
void validate_units(const CampaignPlan& plan, int jobs);

/// (unit, controller) pairs already flown.
using DoneSet = std::set<std::pair<std::int64_t, std::string>>;

/// Called once per finished run, one call at a time (under a lock), from a worker thread.
using RecordDone = std::function<void(const campaign::FlightRecord& r)>;

struct FlyOptions {
  int jobs = 0;                             ///< threads, 0 = all cores
  const DoneSet* skip = nullptr;            ///< runs not flown again (resume)
  const std::atomic<bool>* stop = nullptr;  ///< when it turns true no further run starts
  /// Fly the flights that can share a lane group together (docs/performance.md#lanes); the
  /// records are the same bits either way.
  bool lanes = true;
};

/// Flies every controller on each of `units` (skipping those in `o.skip`) and hands each
/// record to `done`.
void fly_units(const CampaignPlan& plan, const std::vector<std::int64_t>& units,
               const FlyOptions& o, const RecordDone& done);

/// Called after each finished run with (runs finished, runs in all); one call at a time.
using CampaignProgress = std::function<void(std::size_t done, std::size_t total)>;

/// The whole campaign in memory: every record, sorted by (sweep point, flight, controller).
[[nodiscard]] std::vector<campaign::FlightRecord> run_campaign_in_memory(
    const campaign::Campaign& c, int jobs, const CampaignProgress& progress = {});

}  // namespace quadtwist::study
