#include "law_step.hpp"

namespace quadtwist::fw {

void law_step(Law& law, const float (&x)[embedded::kStateSize], const embedded::Reference<float>& r,
              embedded::Output<float>& out, float ts) noexcept {
  law.compute(x, r, out);
  law.advance(ts);
}

}  // namespace quadtwist::fw
