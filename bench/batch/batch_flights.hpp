// quadtwist — the scenario side of the batched kernel prototype
// (docs/performance.md#a-batched-kernel-measured): turns one Scenario per flight into the plain
// parameters of batch_kernel.hpp, evaluates the reference and the disturbance once per sample for
// the whole batch (the library's own functions), and dispatches to the ISA the CPU has.
// Not part of the library or the CLI.
#pragma once

#include <string_view>
#include <vector>

#include "batch_kernel.hpp"
#include "quadtwist/sim/scenario.hpp"

namespace quadtwist::batch {

enum class Isa { kSse2, kAvx2, kAvx512 };
inline constexpr Isa kIsas[] = {Isa::kSse2, Isa::kAvx2, Isa::kAvx512};

[[nodiscard]] std::string_view name(Isa isa) noexcept;
[[nodiscard]] std::string_view name(Math m) noexcept;
[[nodiscard]] int lane_width(Isa isa) noexcept;
/// Whether this CPU runs `isa` (__builtin_cpu_supports).
[[nodiscard]] bool supported(Isa isa) noexcept;

/// Flights prepared for the kernel: the shared parameters and one LaneInit per flight.
struct Batch {
  Scenario base;  ///< flight 0's scenario (reference, disturbance, loop constants)
  SharedParams shared;
  std::vector<LaneInit> lanes;
};

/// Throws InputError unless every flight is in the kernel's scope (the ideal world, coupling
/// attitude, stsmc, anti-windup none) and the flights differ only in vehicle.mass,
/// controller.model.mass, controller.thrust_floor and initial_state.
[[nodiscard]] Batch make_batch(const std::vector<Scenario>& flights);

/// Flies the batch in lanes of `isa` (which must be supported) with math `m`; one result per
/// flight, in order.
[[nodiscard]] std::vector<LaneResult> fly(const Batch& b, Isa isa, Math m);

/// The reference: `simulate(sc)` of one flight, with the same outputs (Σ ‖e_p‖² from an
/// observer of every sample).
[[nodiscard]] LaneResult fly_scalar(const Scenario& sc);

}  // namespace quadtwist::batch
