// Every input the fuzzers (tests/fuzz/, docs/fuzzing.md) found a bug with, replayed in the
// normal build: it must parse or throw InputError — no other exception, no crash, no hang —
// and when it parses, to_yaml must round-trip. tests/fuzz/regressions/scenario/ holds scenario
// YAML; tests/fuzz/regressions/set/ holds --set inputs in the fuzz_set format.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <typeinfo>
#include <vector>

#include "fuzz/fuzz_input.hpp"
#include "quadtwist/io/scenario_io.hpp"

namespace quadtwist {
namespace {

const std::filesystem::path kRegressions =
    std::filesystem::path(QUADTWIST_SOURCE_DIR) / "tests" / "fuzz" / "regressions";

std::string read_file(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<std::filesystem::path> files_under(const std::filesystem::path& dir) {
  std::vector<std::filesystem::path> out;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    if (e.is_regular_file()) out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

void expect_parses_or_input_error(const std::string& yaml, const std::vector<std::string>& sets,
                                  const std::filesystem::path& file) {
  SCOPED_TRACE(file.string());
  try {
    const Scenario sc = parse_scenario(yaml, file.string(), sets);
    const auto violation = fuzz::roundtrip_violation(sc);
    EXPECT_FALSE(violation) << *violation;
  } catch (const InputError&) {
    // bad input, reported as such
  } catch (const std::exception& e) {
    ADD_FAILURE() << "escaped with " << typeid(e).name() << ": " << e.what();
  }
}

TEST(FuzzRegression, EveryScenarioReproducerParsesOrIsBadInput) {
  const auto files = files_under(kRegressions / "scenario");
  EXPECT_FALSE(files.empty());
  for (const auto& f : files) expect_parses_or_input_error(read_file(f), {}, f);
}

TEST(FuzzRegression, EverySetReproducerParsesOrIsBadInput) {
  const auto files = files_under(kRegressions / "set");
  EXPECT_FALSE(files.empty());
  for (const auto& f : files) {
    const fuzz::SetInput in = fuzz::decode_set_input(read_file(f));
    expect_parses_or_input_error(in.base_yaml, in.overrides, f);
  }
}

TEST(FuzzRegression, CommaAtDocumentLevelIsMalformedYaml) {
  // yaml-cpp 0.7 loops forever on it (LoadAll yields empty documents without end).
  for (const std::string text : {", ", "- a\n,\n", "---\n,", "a: 1\n---\n, b"}) {
    SCOPED_TRACE(text);
    try {
      (void)parse_scenario(text, "f.yaml");
      ADD_FAILURE() << "parsed";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("malformed YAML"), std::string::npos) << e.what();
    }
  }
  try {
    (void)parse_scenario("", "f.yaml", {"duration=,"});
    ADD_FAILURE() << "parsed";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("not valid YAML"), std::string::npos) << e.what();
  }
}

TEST(FuzzRegression, RecursiveAliasAndDeepNestingAreBadInput) {
  // A self-referencing anchor is a cycle: the walk over the nodes recursed until the stack
  // overflowed (or the key paths exhausted memory).
  const std::string deep = "a: " + std::string(80, '[') + std::string(80, ']');
  for (const std::string& text :
       std::vector<std::string>{"b: &b [*b, *b]\n", "controller: &c {model: *c}\n", deep}) {
    SCOPED_TRACE(text.substr(0, 40));
    try {
      (void)parse_scenario(text, "f.yaml");
      ADD_FAILURE() << "parsed";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("levels deep"), std::string::npos) << e.what();
    }
  }
  for (const std::string& set :
       std::vector<std::string>{"controller={mu: &a [*a]}", "controller.mu=" + deep.substr(3)}) {
    SCOPED_TRACE(set.substr(0, 40));
    EXPECT_THROW((void)parse_scenario("", "f.yaml", {set}), InputError);
  }
}

}  // namespace
}  // namespace quadtwist
