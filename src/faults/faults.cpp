#include "quadtwist/faults/faults.hpp"

#include <algorithm>
#include <utility>

namespace quadtwist {

const char* to_string(FaultType t) noexcept {
  switch (t) {
    case FaultType::kRotor:
      return "rotor";
    case FaultType::kThrustLimit:
      return "thrust_limit";
    case FaultType::kSensorDropout:
      return "sensor_dropout";
  }
  return "?";
}

const char* to_string(FaultChannel c) noexcept {
  switch (c) {
    case FaultChannel::kPosition:
      return "position";
    case FaultChannel::kAttitude:
      return "attitude";
    case FaultChannel::kVelocity:
      return "velocity";
    case FaultChannel::kRates:
      return "rates";
  }
  return "?";
}

FaultSchedule::FaultSchedule(std::vector<FaultParams> faults)
    : faults_(std::move(faults)), spans_(faults_.size()) {
  has_dropouts_ = std::any_of(faults_.begin(), faults_.end(), [](const FaultParams& f) {
    return f.type == FaultType::kSensorDropout;
  });
}

const FaultEffect& FaultSchedule::begin_sample(double t) noexcept {
  effect_ = FaultEffect{};
  for (std::size_t i = 0; i < faults_.size(); ++i) {
    const FaultParams& f = faults_[i];
    FaultSpan& s = spans_[i];
    const bool on = f.active_at(t);
    if (on && !s.active_from) s.active_from = t;
    if (!on && s.active_from && !s.active_until) s.active_until = t;
    if (!on) continue;
    switch (f.type) {
      case FaultType::kRotor: {
        double& e = effect_.effectiveness[f.rotor - 1];
        e = std::min(e, f.effectiveness);  // overlapping: the smaller wins
        effect_.rotors_degraded = true;
        break;
      }
      case FaultType::kThrustLimit:
        effect_.thrust_scale = std::min(effect_.thrust_scale, f.scale);  // the smallest wins
        effect_.thrust_limited = true;
        break;
      case FaultType::kSensorDropout:
        effect_.dropout[static_cast<std::size_t>(f.channel)] = true;
        effect_.any_dropout = true;
        break;
    }
  }
  return effect_;
}

void FaultSchedule::hold_dropouts(Vec12& seen) noexcept {
  if (have_last_) {
    for (std::size_t c = 0; c < 4; ++c) {
      if (!effect_.dropout[c]) continue;
      const auto at = static_cast<Eigen::Index>(3 * c);
      seen.segment<3>(at) = last_seen_.segment<3>(at);
    }
  }
  last_seen_ = seen;
  have_last_ = true;
}

}  // namespace quadtwist
