// quadtwist CLI — `reproduce`, section 8 "tuned against tuned" (docs/tuning.md). The tunings and
// verdicts are the library's (study/reproduce_tuned.hpp), the files and the Markdown
// report/reproduce_sections.hpp's; here progress and warnings go to stderr.
#include "quadtwist/study/reproduce_tuned.hpp"

#include <iostream>

#include "quadtwist/report/reproduce_sections.hpp"
#include "tune.hpp"

namespace quadtwist::app {

namespace fs = std::filesystem;

TunedSection tuned_section(const ReproduceArgs& a, const fs::path& out) {
  study::ReproduceOptions o = reproduce_options(a);
  o.out = out;
  const study::TunedRuns runs =
      study::run_tuned(o, [](const std::string& line) { std::cerr << line << "\n"; });
  const std::vector<std::string> figures =
      report::write_tuned_section(runs, out, o.plots, o.jobs, &std::cerr);
  report::SectionText text = report::tuned_text(study::tuned_section_data(runs), figures, o.plots);
  TunedSection sec;
  sec.markdown = std::move(text.markdown);
  sec.console = std::move(text.console);
  return sec;
}

}  // namespace quadtwist::app
