// The `--set` overrides of parse_scenario (docs/scenario-reference.md#merge-rules): a plain
// number, word or list of numbers is read without the YAML parser, and the parsed base text is
// kept per thread between calls. Both are shortcuts: every scenario must be the one the
// parser-only path gives (a value with a trailing YAML comment always takes the parser), and
// no override of one call may show in the next.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "quadtwist/io/presets.hpp"
#include "quadtwist/io/scenario_io.hpp"

namespace quadtwist {
namespace {

std::string base_text() { return std::string(find_preset("paper-deadband")->yaml); }

std::string parsed(const std::string& text, const std::vector<std::string>& sets) {
  return to_yaml(parse_scenario(text, "overrides.yaml", sets));
}

/// KEY=VALUE with a YAML comment after the value: never a plain value, so YAML::Load reads it.
std::vector<std::string> through_parser(const std::vector<std::string>& sets) {
  std::vector<std::string> out;
  for (const std::string& s : sets) out.push_back(s + " # via the parser");
  return out;
}

TEST(ScenarioOverrides, PlainValuesGiveTheParsersScenario) {
  // Every case but the first parses; the first fails validation either way.
  const std::vector<std::vector<std::string>> cases = {
      {"vehicle.mass=-0"},
      {"vehicle.mass=1.25"},
      {"vehicle.inertia=[0.006, 0.0055, 1.1e-2]"},
      {"initial_state.position=[-0.5, 0.25, 3]"},
      {"controller.type=stsmc", "controller.lambda1=[1, 2, 3, 4, 5, 6]"},
      {"controller.type=astsmc", "controller.adaptation=dual_layer", "seed=18446744073709551615"},
      {"duration=2.5E+0", "sample_time=0.002", "substeps=3"},
      {"reference.type=setpoint", "reference.type=helix"},
      {"disturbance=[]"},
  };
  for (const auto& sets : cases) {
    SCOPED_TRACE(sets.front());
    std::string fast, slow, fast_error, slow_error;
    try {
      fast = parsed(base_text(), sets);
    } catch (const InputError& e) {
      fast_error = e.reason();
    }
    try {
      slow = parsed(base_text(), through_parser(sets));
    } catch (const InputError& e) {
      slow_error = e.reason();
    }
    EXPECT_EQ(fast, slow);
    EXPECT_EQ(fast_error, slow_error);
    EXPECT_EQ(fast.empty(), &sets == &cases.front()) << fast_error;
  }
  // The shortcut must not take what YAML reads as something else than the text.
  EXPECT_THROW((void)parse_scenario(base_text(), "overrides.yaml", {"vehicle.mass=null"}),
               InputError);
  EXPECT_THROW((void)parse_scenario(base_text(), "overrides.yaml", {"vehicle.mass=~"}), InputError);
  EXPECT_THROW((void)parse_scenario(base_text(), "overrides.yaml", {"vehicle.mass=[1, 2]"}),
               InputError);
}

TEST(ScenarioOverrides, NoOverrideOutlivesItsCall) {
  const std::string text = base_text();
  const std::string plain = parsed(text, {});
  EXPECT_NE(parsed(text, {"vehicle.mass=1.4", "reference.type=setpoint"}), plain);
  EXPECT_EQ(parsed(text, {}), plain);
  EXPECT_NE(parsed(text, {"wind.mean=[1, 0, 0]", "controller.type=pid"}), plain);
  EXPECT_EQ(parsed(text, {}), plain);
  // An empty text is the defaults; an override of it does not stay either.
  const std::string defaults = parsed("", {});
  EXPECT_NE(parsed("", {"duration=3"}), defaults);
  EXPECT_EQ(parsed("", {}), defaults);
  // The same text from two sources: each error names its own source.
  try {
    (void)parse_scenario(text, "first.yaml", {"vehicle.mass=-1"});
    FAIL() << "a negative mass was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "first.yaml (--set vehicle.mass=-1)") << e.what();
  }
  try {
    (void)parse_scenario(text, "second.yaml", {"vehicle.mass=-1"});
    FAIL() << "a negative mass was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "second.yaml (--set vehicle.mass=-1)") << e.what();
  }
}

}  // namespace
}  // namespace quadtwist
