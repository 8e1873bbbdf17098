// quadtwist — `reproduce` section 10, the worst world for each law: its files and its Markdown
// (report/reproduce_sections.hpp, study/reproduce_worst.hpp).
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cmath>

#include "quadtwist/report/falsify.hpp"
#include "quadtwist/report/reproduce_sections.hpp"
#include "quadtwist/study/controller_name.hpp"

namespace quadtwist::report {

namespace fs = std::filesystem;

namespace {

std::string rho_text(double rho) {
  return std::isfinite(rho) ? fmt::format("{:.3g}", rho) : robustness_text(rho);
}

std::string folder(const study::WorstContender& w) {
  return "worst-world/" + study::ControllerName::controller_file_name(w.contender);
}

/// `name` ∈ [lo, hi] for each searched value.
std::string box_text(const falsify::Problem& p) {
  std::vector<std::string> parts;
  for (const falsify::SearchValue& s : p.search) {
    parts.push_back(fmt::format("`{}` {:g}–{:g}", s.name, s.lower, s.upper));
  }
  return fmt::format("{}", fmt::join(parts, ", "));
}

std::string point_text(const falsify::Problem& p, const falsify::Evaluation& e) {
  std::vector<std::string> parts;
  for (std::size_t i = 0; i < p.search.size(); ++i) {
    parts.push_back(fmt::format("{} = {:.4g}", p.search[i].name, e.values[i]));
  }
  return fmt::format("{}", fmt::join(parts, ", "));
}

}  // namespace

void write_worst_section(const study::WorstRuns& runs, const fs::path& out, bool plots,
                         std::ostream* log, const FalsifyOutputOptions& options) {
  if (runs.skipped) return;
  for (const study::WorstContender& w : runs.contenders) {
    if (!w.searched) continue;
    write_falsify_outputs(out / folder(w), w.problem, {w.run}, plots, log, options);
  }
}

SectionText worst_text(const study::WorstRuns& runs) {
  SectionText t;
  if (runs.skipped) return t;
  std::string& md = t.markdown;
  md += "## 10. The worst world for each law\n\n";
  md += fmt::format(
      "Section 9 moves one axis at a time. Here each contender with a `tracks` margin on at "
      "least one axis is searched over **its own margin box** — every axis from its base value "
      "to that contender's margin there, the sensor delays tied as in the sweep, the two mass "
      "sweeps one value from the low margin to the high, an axis without a margin left at the "
      "base — at the base point with the nominal inertia, the start at the origin and seed 1, "
      "for the requirement `tracks: {}` (docs/falsify.md; every sample of the steady window "
      "within 5 cm, stricter than section 9's steady RMSE). `quadtwist falsify`'s default "
      "search (`auto`), {} evaluations, one run. \"Alone\" flies each axis at its margin with "
      "the others at the base: a law that holds there and is falsified inside the box is "
      "broken by a combination.\n\n",
      runs.formula, runs.budget);
  md +=
      "| contender | its box | ρ at the base | each axis alone (min ρ) | search | lowest ρ, "
      "at |\n|---|---|---|---|---|---|\n";
  std::vector<std::string> combination, alone_fails, not_falsified, none;
  for (const study::WorstContender& w : runs.contenders) {
    if (!w.searched) {
      none.push_back(w.contender);
      md += fmt::format(
          "| {} | no `tracks` margin beyond the base on any axis | | | not "
          "searched | |\n",
          w.contender);
      continue;
    }
    const falsify::Problem& p = w.problem;
    const std::size_t q = p.requirement_index;
    double alone = w.rho_base;
    for (double r : w.rho_alone) alone = std::min(alone, r);
    const falsify::Evaluation& b = w.run.evaluations[w.run.best];
    const auto f = w.run.first_falsification(q);
    md += fmt::format("| {} | {} | {} | {} | {} | {} at {} ([files]({}/)) |\n", w.contender,
                      box_text(p), rho_text(w.rho_base), rho_text(alone),
                      f ? fmt::format("falsified at evaluation {}", *f)
                        : fmt::format("not falsified in {} evaluations", w.run.evaluations.size()),
                      rho_text(b.rho[q]), point_text(p, b), folder(w));
    if (f && w.holds_alone()) {
      combination.push_back(w.contender);
    } else if (f) {
      alone_fails.push_back(w.contender);
    } else {
      not_falsified.push_back(w.contender);
    }
  }
  md += "\n**Verdict.** ";
  if (!combination.empty()) {
    md += fmt::format(
        "Broken by a combination inside their own margins (each holds every axis alone at its "
        "margin on this requirement): {}. ",
        fmt::join(combination, ", "));
  } else {
    md += "No law that holds every axis alone is broken by a combination at this budget. ";
  }
  if (!alone_fails.empty()) {
    md += fmt::format(
        "Falsified, but one axis alone at its margin already breaks this stricter requirement: "
        "{}. ",
        fmt::join(alone_fails, ", "));
  }
  if (!not_falsified.empty()) {
    md += fmt::format("Not falsified in {} evaluations (which proves nothing): {}. ", runs.budget,
                      fmt::join(not_falsified, ", "));
  }
  if (!none.empty()) md += fmt::format("Not searched (no margin): {}.", fmt::join(none, ", "));
  md +=
      "\n\nEach contender's folder holds `history.csv`, `summary.json`, `report.md` and the "
      "counterexample `counterexamples/…-run1.yaml`, which `quadtwist run` flies again to the "
      "same robustness.\n\n";
  t.console.push_back(fmt::format(
      "  worst world (section 10):             combination breaks {}{}",
      combination.empty() ? std::string("none") : fmt::format("{}", fmt::join(combination, ", ")),
      not_falsified.empty() ? std::string()
                            : fmt::format("; not falsified: {}", fmt::join(not_falsified, ", "))));
  return t;
}

}  // namespace quadtwist::report
