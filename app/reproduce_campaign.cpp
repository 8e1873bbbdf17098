// quadtwist CLI — `reproduce`, claim 6: "robust to disturbances and model uncertainty", tested
// by a Monte Carlo campaign of paper-realistic (docs/campaigns.md). The campaigns and verdicts
// are the library's (study/reproduce_claim6.hpp), the folders and the Markdown its writers'
// (report/reproduce_paper.hpp); this forwards, with progress and warnings on stderr.
#include <iostream>

#include "quadtwist/report/reproduce_paper.hpp"
#include "quadtwist/study/reproduce_claim6.hpp"
#include "reproduce_realistic.hpp"

namespace quadtwist::app {

namespace fs = std::filesystem;

ClaimSix claim_six(const ReproduceArgs& a, const fs::path& out) {
  study::ReproduceOptions o = reproduce_options(a);
  o.out = out;
  const study::Claim6Study s =
      study::reproduce_claim6(o, [](const std::string& line) { std::cerr << line << '\n'; });
  const report::Claim6Files files = report::write_claim6_outputs(s, out, o.plots, &std::cerr);
  return {report::claim6_markdown(s, files), std::string(study::to_string(s.verdict)),
          std::string(study::to_string(s.dead_band_verdict))};
}

}  // namespace quadtwist::app
