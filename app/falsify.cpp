// quadtwist CLI — `falsify` (docs/falsify.md): progress on stderr, the journal of finished runs
// that --resume reads, and the console lines around the library's searches
// (falsify/falsify.hpp) and writers (report/falsify.hpp).
#include "falsify.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <iostream>
#include <mutex>

#include "quadtwist/io/results.hpp"
#include "quadtwist/report/falsify.hpp"
#include "quadtwist/study/controller_name.hpp"

namespace quadtwist::app {

namespace fs = std::filesystem;

namespace {

constexpr const char* kJournal = "falsify.partial";  // one file per finished run

fs::path journal_file(const fs::path& out, const falsify::Problem& p, const falsify::RunRecord& r) {
  return out / kJournal /
         fmt::format("{}-run{}.json",
                     study::ControllerName::controller_file_name(p.controllers[r.controller]),
                     r.run);
}

}  // namespace

int cmd_falsify(const FalsifyArgs& a) {
  falsify::Problem p = falsify::load_problem(a.file, a.sets);
  if (a.budget > 0) p.max_evaluations = a.budget;
  if (a.runs > 0) p.runs = a.runs;
  if (!a.algorithm.empty()) {
    const auto& names = falsify::algorithm_names();
    if (std::find(names.begin(), names.end(), a.algorithm) == names.end()) {
      throw InputError("--algorithm", a.algorithm,
                       fmt::format("unknown algorithm (allowed: {})", fmt::join(names, ", ")));
    }
    p.algorithm = a.algorithm;
  }
  const fs::path out =
      a.out.empty() ? fs::path("results") / fs::path(a.file).stem() : fs::path(a.out);
  std::error_code ec;
  fs::create_directories(out / kJournal, ec);
  if (ec || !fs::is_directory(out)) {
    throw InputError("--out " + out.string(), "", "cannot create the directory");
  }
  // The manifest with the command line's budget and runs.
  const std::string manifest =
      fmt::format("{}\n{} {} {}\n", p.manifest, p.max_evaluations, p.runs, p.algorithm);
  const fs::path mfile = out / kJournal / "manifest.txt";
  std::vector<falsify::RunRecord> done;
  if (a.resume) {
    if (!fs::exists(mfile)) {
      throw InputError("--resume", "",
                       fmt::format("{} holds no falsification to resume", out.string()));
    }
    if (read_text_file(mfile) != manifest) {
      throw InputError("--resume", "",
                       fmt::format("{} holds a different falsification (another file, --set, "
                                   "--budget or --runs); run it without --resume into another "
                                   "--out",
                                   out.string()));
    }
    for (const auto& e : fs::directory_iterator(out / kJournal, ec)) {
      if (e.path().extension() != ".json") continue;
      falsify::RunRecord r;
      if (report::parse_run_record(p, read_text_file(e.path()), r)) done.push_back(std::move(r));
    }
  } else {
    // A fresh start: the journal of an earlier falsification here is dropped.
    fs::remove_all(out / kJournal, ec);
    fs::create_directories(out / kJournal, ec);
    write_file_atomic(mfile, manifest);
  }
  const std::int64_t pairs = static_cast<std::int64_t>(p.controllers.size()) * p.runs;
  if (!a.quiet) {
    std::cerr << fmt::format(
        "falsify {}: {} searched values, {} at most {} evaluations × {} runs × {} controllers "
        "(stop {}){}, into {}\n",
        p.requirement, p.search.size(), p.algorithm, p.max_evaluations, p.runs,
        p.controllers.size(), p.stop_first ? "first" : "worst",
        done.empty() ? std::string() : fmt::format(", {} runs already done", done.size()),
        out.string());
  }
  std::atomic<std::int64_t> evaluations{0};
  std::int64_t finished = static_cast<std::int64_t>(done.size());
  const bool tty = ::isatty(2) != 0;
  std::mutex print;
  auto last = std::chrono::steady_clock::now();
  const auto on_eval = [&] {
    const std::int64_t n = ++evaluations;
    if (a.quiet || !tty) return;
    const std::lock_guard<std::mutex> g(print);
    const auto now = std::chrono::steady_clock::now();
    if (now - last < std::chrono::milliseconds(500)) return;
    last = now;
    std::cerr << fmt::format("\rfalsify: {} evaluations, {}/{} runs finished   ", n, finished,
                             pairs);
  };
  const auto on_run = [&](const falsify::RunRecord& r) {
    write_file_atomic(journal_file(out, p, r), report::run_record_json(r));
    ++finished;
    if (a.quiet) return;
    const std::lock_guard<std::mutex> g(print);
    std::cerr << fmt::format("{}falsify {} run {}/{}: {}\n", tty ? "\r" : "",
                             p.controllers[r.controller], r.run, p.runs, report::run_verdict(p, r));
  };
  const std::vector<falsify::RunRecord> runs =
      falsify::run_all(p, a.jobs, std::move(done), on_run, on_eval);
  report::write_falsify_outputs(out, p, runs, !a.no_plots, &std::cerr);
  for (std::size_t c = 0; c < p.controllers.size(); ++c) {
    std::vector<const falsify::RunRecord*> rs;
    for (const auto& r : runs) {
      if (r.controller == c) rs.push_back(&r);
    }
    const report::FalsifyStats s = report::falsify_stats(p, rs);
    const falsify::RunRecord& w = *rs[s.worst];
    const double rho = w.evaluations.empty() ? 0.0 : w.evaluations[w.best].rho[p.requirement_index];
    if (s.falsified > 0) {
      fmt::print(
          "{}: falsified in {} of {} runs (evaluations to falsify: mean {:.1f}, median {:.1f}, "
          "max {:.0f}); lowest ρ = {} (run {}): {}\n",
          p.controllers[c], s.falsified, s.runs, s.mean, s.median, s.max,
          report::robustness_text(rho), w.run, (out / report::counterexample_name(p, w)).string());
    } else {
      fmt::print("{}: not falsified in {} runs × {} evaluations; closest ρ = {} (run {}): {}\n",
                 p.controllers[c], s.runs, p.max_evaluations, report::robustness_text(rho), w.run,
                 (out / report::counterexample_name(p, w)).string());
    }
  }
  fs::remove_all(out / kJournal, ec);  // finished: nothing left to resume
  fmt::print("falsify: report {}\n", (out / "report.md").string());
  print_html_line(write_html_safe(out, a.no_html));
  return kExitOk;
}

}  // namespace quadtwist::app
