// quadtwist check: a scenario against the paper's conditions
// (docs/controller.md#theory-checks-check).
#include <fmt/format.h>

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <optional>
#include <string>
#include <vector>

#include "commands.hpp"
#include "quadtwist/control/theory.hpp"
#include "quadtwist/io/scenario_io.hpp"

namespace quadtwist::app {

namespace {

std::optional<Vec6> parse_delta(const std::string& text) {
  if (text.empty()) return std::nullopt;
  std::string s = text;
  for (char& ch : s) {
    if (ch == '[' || ch == ']') ch = ' ';
  }
  std::vector<double> vals;
  std::size_t pos = 0;
  while (pos <= s.size()) {
    const std::size_t comma = s.find(',', pos);
    const std::string part =
        s.substr(pos, comma == std::string::npos ? std::string::npos : comma - pos);
    char* end = nullptr;
    const double v = std::strtod(part.c_str(), &end);
    bool only_space = end != part.c_str();
    for (const char* p = end; only_space && *p; ++p)
      only_space = std::isspace(static_cast<unsigned char>(*p));
    if (!only_space || !std::isfinite(v) || v < 0.0) {
      throw InputError("--delta " + text, "",
                       fmt::format("expected a non-negative number or 6 of them "
                                   "(x, y, z, phi, theta, psi), got '{}'",
                                   part));
    }
    vals.push_back(v);
    if (comma == std::string::npos) break;
    pos = comma + 1;
  }
  if (vals.size() == 1) return Vec6::Constant(vals[0]);
  if (vals.size() != 6) {
    throw InputError("--delta " + text, "",
                     fmt::format("expected 1 or 6 values, got {}", vals.size()));
  }
  Vec6 d;
  for (int i = 0; i < 6; ++i) d[i] = vals[static_cast<std::size_t>(i)];
  return d;
}

}  // namespace

int cmd_check(const std::string& spec, const std::vector<std::string>& sets,
              const std::string& controller, const std::string& delta_text) {
  const std::optional<Vec6> delta = parse_delta(delta_text);
  const LoadedScenario ls = load_with_controller(spec, sets, controller);
  const Scenario& sc = ls.scenario;
  const TheoryReport rep = check_theory(sc, delta);
  fmt::print("{} — theory checks for {} (docs/controller.md#theory-checks-check)\n", ls.name,
             to_string(sc.controller.type));
  for (const Condition& c : rep.conditions) {
    fmt::print("  [{}] {}: {}\n", c.holds ? " ok " : "FAIL", c.name, c.value);
  }
  const char* sym[6] = {"x", "y", "z", "phi", "theta", "psi"};
  fmt::print("  disturbance-derivative bound delta ({}):\n   ",
             rep.delta_from_scenario ? "from the scenario's disturbances: sum |a*w| over sines"
                                     : "from --delta");
  for (int i = 0; i < 6; ++i) {
    fmt::print(" {} {}", sym[i],
               std::isfinite(rep.delta[i]) ? fmt::format("{:.4g}", rep.delta[i]) : "unbounded");
  }
  fmt::print("\n");
  if (!rep.delta.allFinite()) {
    fmt::print(
        "  note: a step disturbance has no bounded derivative, so eq. (24) gives no finite "
        "bound on those axes; pass --delta V to assume one\n");
  }
  if (rep.has_bound) {
    fmt::print(
        "  eq. (24) lower bound on lambda1, and when the adaptive lambda1 first exceeds it:\n");
    for (int i = 0; i < 6; ++i) {
      std::string bound, met;
      if (std::isnan(rep.bound[i])) {
        bound = "none (epsilon <= 4)";
      } else if (!std::isfinite(rep.bound[i])) {
        bound = "unbounded";
      } else {
        bound = fmt::format("{:.3f}", rep.bound[i]);
      }
      const auto& m = rep.met_at[static_cast<std::size_t>(i)];
      if (m) {
        met = fmt::format("met at t = {:.2f} s", *m);
      } else if (rep.diverged) {
        met = fmt::format("not met before the run diverged at t = {:.3f} s (max lambda1 {:.3f})",
                          rep.diverged_at, rep.lambda1_max[i]);
      } else {
        met = fmt::format("not met within {:g} s (max lambda1 {:.3f})", sc.duration,
                          rep.lambda1_max[i]);
      }
      fmt::print("    {:<6} lambda1 > {:<10} {}\n", sym[i], bound, met);
    }
  } else if (!rep.bound_note.empty()) {
    fmt::print("  {}\n", rep.bound_note);
  } else {
    fmt::print("  eq. (24) applies to astsmc only (its lambda2 follows eq. 22)\n");
  }
  const bool ok = rep.all_hold();
  fmt::print("  verdict: {}\n",
             ok ? "every condition holds" : "a condition fails: the proof does not apply");
  return ok ? kExitOk : kExitCheckFailed;
}

}  // namespace quadtwist::app
