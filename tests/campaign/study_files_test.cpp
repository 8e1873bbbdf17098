// The study files of "which law survives" (docs/campaigns.md#which-law-survives):
// campaigns/envelope-laws.yaml holds the nine labelled contenders, the moved base, the
// criteria and the seven sweeps, each including the base value; tunings/envelope-laws.yaml
// tunes the same contenders over the same base, so the two tables cannot drift apart.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "quadtwist/campaign/campaign.hpp"
#include "quadtwist/tune/tune.hpp"

namespace quadtwist::campaign {
namespace {

std::string text(const std::string& rel) {
  std::ifstream in(std::string(QUADTWIST_SOURCE_DIR) + "/" + rel);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(StudyFiles, EnvelopeLawsIsTheStudyAndItsTuningFileTunesTheSameContenders) {
  const Campaign c =
      parse_campaign(text("campaigns/envelope-laws.yaml"), "envelope-laws.yaml", {}, false);
  EXPECT_EQ(c.controllers,
            (std::vector<std::string>{"paper", "dead band", "dual-layer", "dual-layer+freeze",
                                      "barrier", "barrier+freeze", "stsmc", "smc", "pid"}));
  EXPECT_EQ(c.flights, 100);
  EXPECT_DOUBLE_EQ(c.duration, 20.0);
  ASSERT_EQ(c.criteria.size(), 2u);
  EXPECT_EQ(c.criteria[0].name, "tracks");
  EXPECT_EQ(c.criteria[1].name, "flies");
  ASSERT_EQ(c.sweeps.size(), 7u);
  // Every sweep includes the base value (where the base tables are read).
  for (const Sweep& s : c.sweeps) {
    const double base = s.keys[0].base[0];
    bool found = false;
    for (const auto& v : s.values) found = found || v[0] == base || (std::isnan(base) && v[0] == 1);
    EXPECT_TRUE(found) << s.label;
  }
  ASSERT_EQ(c.vary.size(), 2u);
  EXPECT_EQ(c.vary[0].path, "vehicle.inertia");
  EXPECT_EQ(c.vary[1].path, "initial_state.position");
  // The tuning file: the same base sets and the same labelled contenders.
  const tune::Tuning t = tune::parse_tuning(text("tunings/envelope-laws.yaml"),
                                            "envelope-laws-tuning.yaml", {"duration=1"});
  EXPECT_EQ(t.file_sets, c.file_sets);
  EXPECT_EQ(t.file_controllers, c.controllers);
  EXPECT_EQ(t.contender_sets, c.contender_sets);
  ASSERT_EQ(t.tunings.size(), 9u);
  EXPECT_EQ(t.tunings[2].parameters[0].path, "controller.dual_layer.alpha");
  EXPECT_EQ(t.tunings[4].parameters[0].path, "controller.barrier.width[0:3]");
  EXPECT_EQ(t.tunings[0].parameters[0].path, "controller.beta1[0:3]");
  EXPECT_EQ(t.tunings[8].parameters[0].path, "controller.kp[0:3]");
}

}  // namespace
}  // namespace quadtwist::campaign
