// quadtwist CLI — `reproduce`, section 7: the realistic world (docs/realistic-world.md). The runs
// are the library's (study/reproduce_realistic.hpp), the Markdown, console lines and figures
// report/reproduce_sections.hpp's; here progress and warnings go to stderr.
#include "reproduce_realistic.hpp"

#include <iostream>

#include "quadtwist/report/reproduce_sections.hpp"
#include "quadtwist/study/reproduce_realistic.hpp"

namespace quadtwist::app {

namespace fs = std::filesystem;

RealisticSection realistic_section(const ReproduceArgs& a, const fs::path& out) {
  study::ReproduceOptions o = reproduce_options(a);
  o.out = out;
  const study::RealisticRuns runs =
      study::run_realistic(o, [](const std::string& line) { std::cerr << line << "\n"; });
  report::RealisticFigures figures;
  // Without --full only the PNGs are drawn (no SVG, no data files).
  if (o.plots)
    figures = report::realistic_figures(runs, out, o.jobs, &std::cerr, PlotOptions{o.full, o.full});
  report::SectionText text = report::realistic_text(runs, figures);
  RealisticSection res;
  res.markdown = std::move(text.markdown);
  res.console = std::move(text.console);
  return res;
}

}  // namespace quadtwist::app
