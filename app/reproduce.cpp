// quadtwist reproduce — the main job: the paper's scenario under both readings of the model,
// the dead-band fix, the baselines, and report.md with a verdict on each claim
// (docs/architecture.md#data-flow-of-reproduce). Every number in the report is computed from
// these runs. The sections are the library's: their runs and verdicts as data in study/
// (reproduce_paper, reproduce_claim6, reproduce_realistic, reproduce_tuned, reproduce_survival),
// their files, figures and Markdown in report/ (reproduce_paper.hpp, reproduce_sections.hpp).
// The CLI orchestrates them in the report's order and prints progress, warnings and verdicts.
#include <fmt/format.h>

#include <iostream>

#include "commands.hpp"
#include "quadtwist/io/results.hpp"
#include "quadtwist/report/reproduce_paper.hpp"
#include "quadtwist/report/reproduce_sections.hpp"
#include "quadtwist/study/reproduce_claim6.hpp"
#include "quadtwist/study/reproduce_crazyflie.hpp"
#include "quadtwist/study/reproduce_paper.hpp"
#include "quadtwist/study/reproduce_realistic.hpp"
#include "quadtwist/study/reproduce_survival.hpp"
#include "quadtwist/study/reproduce_tuned.hpp"

namespace quadtwist::app {

namespace fs = std::filesystem;

study::ReproduceOptions reproduce_options(const ReproduceArgs& a) {
  study::ReproduceOptions o;
  o.sets = a.sets;
  o.out = a.out.empty() ? fs::path("results/reproduce") : fs::path(a.out);
  o.plots = !a.no_plots;
  o.jobs = a.jobs;
  o.timeseries_every = a.timeseries_every;
  o.full = a.full;
  o.flights = a.flights;
  o.tune_budget = a.tune_budget;
  o.survival_flights = a.survival_flights;
  o.falsify_budget = a.falsify_budget;
  o.crazyflie_flights = a.crazyflie_flights;
  return o;
}

int cmd_reproduce(const ReproduceArgs& a) {
  const study::ReproduceOptions o = reproduce_options(a);
  const fs::path& out = o.out;
  const study::LogFn log = [](const std::string& line) { std::cerr << line << '\n'; };
  // Sections 1–6: the nine runs, their figures and comparison.md, claim 6's campaigns.
  // The runs' CSVs are thinned as they are written (every n-th row unless --full); the figures
  // are drawn from the series kept in memory, PNG only unless --full.
  study::PaperStudy paper = study::reproduce_paper(o, log);
  report::PaperFigures figures;
  if (o.plots) {
    std::cerr << "reproduce: drawing figures\n";
    figures = report::draw_paper_figures(paper, o.jobs, &std::cerr, PlotOptions{o.full, o.full});
    for (RunRecord& r : paper.runs) r.series.reset();  // drawn: free the full-rate rows
  }
  write_comparison(out, "quadtwist reproduce: every run", paper.runs);
  std::string md = report::paper_claims_markdown(paper);
  // Claim 6: two campaigns of paper-realistic (docs/campaigns.md).
  const study::Claim6Study c6 = study::reproduce_claim6(o, log);
  md += report::claim6_markdown(c6, report::write_claim6_outputs(c6, out, o.plots, &std::cerr));
  md += report::paper_finding_markdown(paper, figures);
  // 7. The realistic world (docs/realistic-world.md). Without --full only PNGs are drawn.
  report::SectionText realistic;
  {
    const study::RealisticRuns runs = study::run_realistic(o, log);
    report::RealisticFigures figs;
    if (o.plots)
      figs = report::realistic_figures(runs, out, o.jobs, &std::cerr, PlotOptions{o.full, o.full});
    realistic = report::realistic_text(runs, figs);
  }
  md += realistic.markdown;
  // 8. Tuned against tuned (docs/tuning.md).
  report::SectionText tuned;
  {
    const study::TunedRuns runs = study::run_tuned(o, log);
    const std::vector<std::string> figs =
        report::write_tuned_section(runs, out, o.plots, o.jobs, &std::cerr);
    tuned = report::tuned_text(study::tuned_section_data(runs), figs, o.plots);
  }
  md += tuned.markdown;
  // 9. Which law survives (docs/campaigns.md#which-law-survives).
  report::SectionText survival;
  bool survival_run = false;
  report::SectionText worst;
  {
    const study::SurvivalRuns runs = study::run_survival(o, log);
    const std::vector<bool> envelopes =
        report::write_survival_section(runs, out, o.plots, o.jobs, &std::cerr);
    survival = report::survival_text(study::survival_section_data(runs), envelopes, o.plots);
    survival_run = !runs.skipped;
    // 10. The worst world for each law, inside its own section-9 margins (docs/falsify.md).
    const study::WorstRuns w = study::run_worst(o, runs, log);
    report::write_worst_section(
        w, out, o.plots, &std::cerr,
        report::FalsifyOutputOptions{a.full ? 1 : std::int64_t{a.timeseries_every}, a.full});
    worst = report::worst_text(w);
  }
  md += survival.markdown;
  // 9.2 Which law survives on a Crazyflie (docs/campaigns.md#which-law-survives-on-a-crazyflie).
  report::SectionText crazyflie;
  bool crazyflie_run = false;
  {
    const study::SurvivalRuns runs = study::run_crazyflie(o, log);
    const std::vector<bool> envelopes =
        report::write_survival_section(runs, out, o.plots, o.jobs, &std::cerr, "crazyflie");
    crazyflie = report::crazyflie_text(study::survival_section_data(runs), envelopes, o.plots);
    crazyflie_run = !runs.skipped;
  }
  md += crazyflie.markdown;
  md += worst.markdown;
  // The campaigns' and tunings' figures keep only their PNGs unless --full.
  if (!a.full) {
    std::vector<fs::path> folders = {out, out / "campaign" / "paper-law",
                                     out / "campaign" / "others", out / "tuned" / "validation"};
    if (survival_run) folders.push_back(out / "survival");
    if (crazyflie_run) folders.push_back(out / "crazyflie");
    (void)drop_figure_extras(folders);
  }
  const int every = a.full ? 1 : a.timeseries_every;
  md += "## Data\n\n";
  md +=
      a.full
          ? std::string(
                "Everything is kept (`--full`): full-rate time series, PNG and SVG "
                "figures, and the data files that `figures/plot.gp` reads.\n")
          : fmt::format(
                "To keep the output small, each run's `timeseries.csv` holds every {}th sample "
                "({:g} ms apart; the rows between are never written), and only the PNG figures "
                "are kept. The metrics, the window tables and the figures are computed from "
                "every sample. `quadtwist reproduce --full` keeps the full-rate series, the SVG "
                "figures and their data; `quadtwist run runs/<preset>/<controller>/scenario.yaml` "
                "re-runs one flight at full rate.\n",
                every, 1e3 * every * paper.scenario().sample_time);
  // The verdicts at a glance, first (the sections follow with their numbers).
  {
    std::string head = "## Verdicts at a glance\n\n";
    std::vector<std::string> lines = report::paper_console(paper);
    lines.push_back(fmt::format("claim 6 robust (campaign): {} (dead band: {})",
                                study::to_string(c6.verdict),
                                study::to_string(c6.dead_band_verdict)));
    for (const auto* sec : {&realistic, &tuned, &survival, &crazyflie, &worst}) {
      for (const std::string& l : sec->console) lines.push_back(l);
    }
    for (std::string l : lines) {
      const auto b = l.find_first_not_of(' ');
      l = b == std::string::npos ? std::string() : l.substr(b);
      // "name:   value" → "name: value"
      if (const auto c = l.find(":  "); c != std::string::npos) {
        const auto v = l.find_first_not_of(' ', c + 1);
        l = l.substr(0, c + 1) + " " + (v == std::string::npos ? std::string() : l.substr(v));
      }
      if (!l.empty()) head += "- " + l + "\n";
    }
    md = head + "\n" + md;
  }
  write_file_atomic(out / "report.md", md);
  fmt::print("reproduce: {} runs; report {}\n", paper.runs.size(), (out / "report.md").string());
  for (const std::string& line : report::paper_console(paper)) fmt::print("{}\n", line);
  fmt::print("  claim 6 robust (campaign):             {} (dead band: {})\n",
             study::to_string(c6.verdict), study::to_string(c6.dead_band_verdict));
  for (const std::string& line : realistic.console) fmt::print("{}\n", line);
  for (const std::string& line : tuned.console) fmt::print("{}\n", line);
  for (const std::string& line : survival.console) fmt::print("{}\n", line);
  for (const std::string& line : crazyflie.console) fmt::print("{}\n", line);
  for (const std::string& line : worst.console) fmt::print("{}\n", line);
  print_html_line(write_html_safe(out, a.no_html));
  return kExitOk;
}

}  // namespace quadtwist::app
