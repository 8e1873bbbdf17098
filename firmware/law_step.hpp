// quadtwist test firmware — one sample of the float law (docs/model.md#discrete-time-execution
// steps 2–4 and 7), in its own translation unit so that its code size and stack use can be read off
// law_step.o and law_step.su.
#pragma once

#include "quadtwist/embedded/law.hpp"

namespace quadtwist::fw {

using Law = embedded::Cascade<float>;

/// compute(x, r) then advance(ts).
void law_step(Law& law, const float (&x)[embedded::kStateSize], const embedded::Reference<float>& r,
              embedded::Output<float>& out, float ts) noexcept;

}  // namespace quadtwist::fw
