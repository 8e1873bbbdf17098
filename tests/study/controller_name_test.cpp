// Controller names `TYPE[:ADAPTATION][+freeze]` (include/quadtwist/study/controller_name.hpp):
// what each part sets, the display and file names, and every kind of bad input.
#include "quadtwist/study/controller_name.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "quadtwist/io/presets.hpp"
#include "quadtwist/io/scenario_io.hpp"

namespace quadtwist::study {
namespace {

std::string reason_of(const std::string& text) {
  std::string reason;
  EXPECT_FALSE(parse_controller_name(text, reason).has_value()) << text;
  return reason;
}

TEST(ControllerName, PlainTypeSetsOnlyTheType) {
  for (const std::string t : {"astsmc", "stsmc", "smc", "pid"}) {
    std::string reason;
    const auto n = parse_controller_name(t, reason);
    ASSERT_TRUE(n.has_value()) << reason;
    EXPECT_EQ(n->name, t);
    EXPECT_EQ(n->type, t);
    EXPECT_TRUE(n->adaptation.empty());
    EXPECT_FALSE(n->freeze);
    EXPECT_EQ(n->overrides(), std::vector<std::string>{"controller.type=" + t});
    EXPECT_EQ(n->file_name(), t);
  }
  EXPECT_EQ(controller_type_list(), (std::vector<std::string>{"astsmc", "stsmc", "smc", "pid"}));
  EXPECT_EQ(controller_types(), "astsmc, stsmc, smc, pid");
}

TEST(ControllerName, AdaptationAndFreeze) {
  std::string reason;
  const auto n = parse_controller_name("astsmc:shtessel+freeze", reason);
  ASSERT_TRUE(n.has_value()) << reason;
  EXPECT_EQ(n->name, "astsmc:shtessel+freeze");
  EXPECT_EQ(n->type, "astsmc");
  EXPECT_EQ(n->adaptation, "shtessel");
  EXPECT_TRUE(n->freeze);
  EXPECT_EQ(n->overrides(),
            (std::vector<std::string>{"controller.type=astsmc", "controller.adaptation=shtessel",
                                      "controller.anti_windup=freeze"}));
  EXPECT_EQ(n->file_name(), "astsmc_shtessel_freeze");

  // `+freeze` without an adaptation keeps the base scenario's adaptation; any type takes it.
  const auto f = parse_controller_name("pid+freeze", reason);
  ASSERT_TRUE(f.has_value()) << reason;
  EXPECT_EQ(f->type, "pid");
  EXPECT_TRUE(f->adaptation.empty());
  EXPECT_TRUE(f->freeze);
  EXPECT_EQ(f->overrides(),
            (std::vector<std::string>{"controller.type=pid", "controller.anti_windup=freeze"}));
}

TEST(ControllerName, AdaptationOverrideResolvesThroughTheSchema) {
  std::string reason;
  const auto n = parse_controller_name("astsmc:shtessel", reason);
  ASSERT_TRUE(n.has_value()) << reason;
  const Scenario sc = parse_scenario("{}", "test.yaml", n->overrides());
  EXPECT_EQ(sc.controller.type, ControllerType::kAstsmc);
  EXPECT_EQ(sc.controller.adaptation, Adaptation::kShtessel);
  const auto p = parse_controller_name("astsmc:paper", reason);
  ASSERT_TRUE(p.has_value());
  EXPECT_EQ(parse_scenario("{controller: {adaptation: shtessel}}", "t.yaml", p->overrides())
                .controller.adaptation,
            Adaptation::kPaper);
}

TEST(ControllerName, FileNameReplacesEverythingOutsideTheSafeSet) {
  EXPECT_EQ(ControllerName::controller_file_name("dead band"), "dead_band");
  EXPECT_EQ(ControllerName::controller_file_name("dual-layer+freeze"), "dual-layer_freeze");
  EXPECT_EQ(ControllerName::controller_file_name("a/b\\c.d'e"), "a_b_c_d_e");
  EXPECT_EQ(ControllerName::controller_file_name("Paper_2"), "Paper_2");
  EXPECT_EQ(ControllerName::controller_file_name("λ1"), "__1");  // two UTF-8 bytes
}

TEST(ControllerName, BadInputNamesTheAllowedWords) {
  EXPECT_EQ(reason_of("astmc"),
            "unknown controller 'astmc' (allowed: astsmc, stsmc, smc, pid) (did you mean "
            "'astsmc'?)");
  EXPECT_EQ(reason_of("quadrotor"),
            "unknown controller 'quadrotor' (allowed: astsmc, stsmc, smc, pid)");
  EXPECT_EQ(reason_of("").rfind("unknown controller '' (allowed: astsmc, stsmc, smc, pid)", 0), 0u);
  EXPECT_EQ(reason_of("quadrotor:paper"),
            "unknown controller 'quadrotor' (allowed: astsmc, stsmc, smc, pid)");
  EXPECT_EQ(reason_of("stsmc:shtessel"),
            "'stsmc:shtessel': only astsmc takes an adaptation "
            "(':shtessel')");
  EXPECT_EQ(reason_of("pid:paper+freeze"),
            "'pid:paper+freeze': only astsmc takes an adaptation (':paper')");
  const std::string unknown = reason_of("astsmc:shtesel");
  EXPECT_NE(unknown.find("'astsmc:shtesel'"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("unknown adaptation 'shtesel' (allowed: paper, shtessel"),
            std::string::npos)
      << unknown;
  EXPECT_NE(unknown.find("(did you mean 'shtessel'?)"), std::string::npos) << unknown;
  EXPECT_NE(reason_of("astsmc:").find("unknown adaptation ''"), std::string::npos);
  // `freeze` is a suffix, not a word of its own.
  EXPECT_EQ(reason_of("astsmc+frozen"),
            "'astsmc+frozen': unknown suffix '+frozen' (allowed: +freeze, at the end of the name)");
  EXPECT_EQ(reason_of("astsmc+freeze:shtessel"),
            "'astsmc+freeze:shtessel': unknown suffix '+freeze:shtessel' (allowed: +freeze, at "
            "the end of the name)");
}

TEST(ControllerName, ThrowingFormsNameFileAndKey) {
  try {
    (void)parse_controller_name("quadrotor", "--controllers", "");
    FAIL() << "no throw";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "--controllers: unknown controller 'quadrotor' (allowed: astsmc, stsmc, smc, "
                 "pid)");
  }
  try {
    (void)parse_controller_names({"astsmc", "pid", "astsmc"}, "c.yaml", "campaign.controllers");
    FAIL() << "no throw";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "c.yaml: campaign.controllers: 'astsmc' is given twice");
  }
  const auto names = parse_controller_names({"pid", "astsmc:paper"}, "f", "k");
  ASSERT_EQ(names.size(), 2u);
  EXPECT_EQ(names[1].adaptation, "paper");
}

}  // namespace
}  // namespace quadtwist::study
