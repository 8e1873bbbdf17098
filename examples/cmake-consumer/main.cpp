// Runs a built-in preset through the installed library and prints its status:
//   quadtwist_consumer [PRESET]   (default paper-deadband)
#include <cstdio>
#include <exception>
#include <string>

#include "quadtwist/io/scenario_io.hpp"
#include "quadtwist/sim/simulator.hpp"

int main(int argc, char** argv) {
  const std::string preset = argc > 1 ? argv[1] : "paper-deadband";
  try {
    const quadtwist::Scenario sc = quadtwist::load_scenario(preset).scenario;
    const quadtwist::RunResult r = quadtwist::simulate(sc);
    const bool ok = r.status == quadtwist::RunStatus::kOk;
    std::printf(
        "%s (quadtwist %s): %s after %lld samples, t = %.3f s, position (%.4f, %.4f, "
        "%.4f) m%s%s\n",
        preset.c_str(), QUADTWIST_VERSION, ok ? "ok" : "diverged",
        static_cast<long long>(r.samples_run), r.final_time, r.final_state[0], r.final_state[1],
        r.final_state[2], ok ? "" : ": ", r.reason.c_str());
    return ok ? 0 : 3;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }
}
