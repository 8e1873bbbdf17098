// quadtwist CLI — `reproduce`, section 9 "Which law survives"
// (docs/campaigns.md#which-law-survives). The campaign, the tuned table and the verdicts are the
// library's (study/reproduce_survival.hpp), the files and the Markdown
// report/reproduce_sections.hpp's; here progress and warnings go to stderr.
#include "reproduce_survival.hpp"

#include <iostream>

#include "quadtwist/report/reproduce_sections.hpp"
#include "quadtwist/study/reproduce_survival.hpp"

namespace quadtwist::app {

namespace fs = std::filesystem;

SurvivalSection survival_section(const ReproduceArgs& a, const fs::path& out) {
  study::ReproduceOptions o = reproduce_options(a);
  o.out = out;
  const study::SurvivalRuns runs =
      study::run_survival(o, [](const std::string& line) { std::cerr << line << "\n"; });
  const std::vector<bool> envelopes =
      report::write_survival_section(runs, out, o.plots, o.jobs, &std::cerr);
  report::SectionText text =
      report::survival_text(study::survival_section_data(runs), envelopes, o.plots);
  SurvivalSection sec;
  sec.markdown = std::move(text.markdown);
  sec.console = std::move(text.console);
  if (!runs.skipped) sec.folders.push_back(out / "survival");
  return sec;
}

}  // namespace quadtwist::app
