// Labelled contenders and the base's `set:` map in a campaign file (docs/campaigns.md#contenders,
// #base-overrides): what a label stands for, in which order its lines apply, and the manifest.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "quadtwist/campaign/campaign.hpp"
#include "quadtwist/io/scenario_io.hpp"

namespace quadtwist::campaign {
namespace {

Campaign parse(const std::string& controllers, const std::string& extra = "") {
  return parse_campaign("campaign:\n  base: paper-deadband\n  flights: 3\n  seed: 2\n" + extra +
                            "  controllers: " + controllers + "\n",
                        "c.yaml", {}, true);
}

TEST(Contenders, ALabelStandsForItsLawNameThenItsSetInFileOrder) {
  const Campaign c = parse(
      "[{name: 'astsmc:dual_layer', set: {controller.dual_layer.alpha: 0.8}}, "
      "{name: paper, set: {controller.adaptation: paper, controller.mu: 0}}, pid]");
  ASSERT_EQ(c.controllers, (std::vector<std::string>{"astsmc:dual_layer", "paper", "pid"}));
  EXPECT_EQ(c.contender_sets.at("astsmc:dual_layer"),
            (std::vector<std::string>{"controller.type=astsmc", "controller.adaptation=dual_layer",
                                      "controller.dual_layer.alpha=0.8"}));
  EXPECT_EQ(c.contender_sets.at("paper"),
            (std::vector<std::string>{"controller.adaptation=paper", "controller.mu=0"}));
  EXPECT_EQ(c.contender_sets.count("pid"), 0u) << "a plain name is not a label";
  const Scenario dl = flight_scenario(c, draw_flight(c, 0), "astsmc:dual_layer");
  EXPECT_EQ(dl.controller.adaptation, Adaptation::kDualLayer);
  EXPECT_DOUBLE_EQ(dl.controller.dual_layer.alpha, 0.8);
  const Scenario p = flight_scenario(c, draw_flight(c, 1), "paper");
  EXPECT_EQ(p.controller.adaptation, Adaptation::kPaper);
  EXPECT_EQ(p.controller.type, ControllerType::kAstsmc) << "the base's type";
  EXPECT_DOUBLE_EQ(p.controller.mu[0], 0.0);
  EXPECT_DOUBLE_EQ(p.controller.mu[5], 0.0) << "a scalar broadcasts";
  EXPECT_NE(c.manifest.find("\"contender_sets\""), std::string::npos);
}

TEST(Contenders, TheBaseSetMovesTheBaseBeforeTheCommandLine) {
  const Campaign c = parse_campaign(
      "campaign:\n  base: paper-deadband\n  set: {vehicle.drag: 0.3, duration: 4}\n"
      "  flights: 1\n  vary:\n    vehicle.drag: {scale: {uniform: [1, 2]}}\n",
      "c.yaml", {"duration=2"}, true);
  EXPECT_EQ(c.file_sets, (std::vector<std::string>{"vehicle.drag=0.3", "duration=4"}));
  EXPECT_DOUBLE_EQ(c.duration, 2.0) << "--set comes after the file's set";
  ASSERT_EQ(c.vary.size(), 1u);
  EXPECT_DOUBLE_EQ(c.vary[0].base[0], 0.3) << "scale uses the moved base";
  EXPECT_NE(c.manifest.find("\"set\""), std::string::npos);
  // Without a set map or labels the manifest has neither key (old campaigns resume as before).
  const Campaign plain = parse("[astsmc, pid]");
  EXPECT_EQ(plain.manifest.find("\"set\""), std::string::npos);
  EXPECT_EQ(plain.manifest.find("contender_sets"), std::string::npos);
}

TEST(Contenders, ASetOnlyTakesControllerKeys) {
  try {
    (void)parse("[{name: a, set: {wind.mean: [1, 0, 0]}}]");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "campaign.controllers[0].set.wind.mean");
  }
}

}  // namespace
}  // namespace quadtwist::campaign
