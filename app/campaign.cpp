// quadtwist CLI — `campaign` runner (docs/campaigns.md): flights on oneTBB threads and, when built
// with MPI and started by mpirun, on several processes; an append-only record of finished flights
// (flushed, so a kill loses at most the flights in progress); resume; progress; Ctrl-C. The outputs
// are written from the records sorted by (flight, controller), so they do not depend on threads,
// processes or the order of completion.
#include "campaign.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <sstream>

#include "commands.hpp"
#include "mpi_ranks.hpp"
#include "quadtwist/campaign/flight.hpp"
#include "quadtwist/io/results.hpp"
#include "quadtwist/metrics/named.hpp"
#include "quadtwist/report/campaign.hpp"
#include "quadtwist/study/campaign_run.hpp"

namespace quadtwist::app {

namespace fs = std::filesystem;

namespace {

std::atomic<bool> g_stop{false};
extern "C" void on_signal(int) { g_stop.store(true); }

/// Progress on stderr: done/total, flights per second, ETA; at most every half second.
class Progress {
 public:
  Progress(std::int64_t total, std::int64_t already, bool quiet, int ranks)
      : total_(total),
        done_(already),
        start_done_(already),
        quiet_(quiet),
        ranks_(ranks),
        t0_(std::chrono::steady_clock::now()),
        tty_(::isatty(2) != 0) {}
  void tick() {
    const std::int64_t d = ++done_;
    if (quiet_) return;
    std::lock_guard lock(m_);
    const auto now = std::chrono::steady_clock::now();
    if (d < total_ && now - last_ < std::chrono::milliseconds(tty_ ? 500 : 5000)) return;
    last_ = now;
    const double secs = std::chrono::duration<double>(now - t0_).count();
    // With MPI each rank counts its own share; the rate and ETA are scaled to the whole.
    const double rate = secs > 0 ? static_cast<double>(d - start_done_) * ranks_ / secs : 0.0;
    const double left = static_cast<double>(total_ - d) / static_cast<double>(ranks_);
    const double eta = rate > 0 ? left * ranks_ / rate : 0.0;
    std::cerr << fmt::format("{}campaign: {}/{} flights, {:.1f} flights/s, ETA {:.0f} s{}",
                             tty_ ? "\r" : "", std::min(d * ranks_, total_), total_, rate, eta,
                             tty_ ? "   " : "\n");
  }
  void finish() {
    if (!quiet_ && tty_) std::cerr << "\n";
  }

 private:
  std::int64_t total_;
  std::atomic<std::int64_t> done_;
  std::int64_t start_done_;
  bool quiet_;
  int ranks_;
  std::chrono::steady_clock::time_point t0_, last_{};
  bool tty_;
  std::mutex m_;
};

std::string partial_name(const MpiRanks& r) {
  return r.size() > 1 ? fmt::format("flights.partial-{}.jsonl", r.rank()) : "flights.partial.jsonl";
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// What changed between two manifests, in words.
std::string manifest_change(const std::string& old_text, const std::string& new_text) {
  using ojson = nlohmann::ordered_json;  // the order of `vary` matters
  ojson a, b;
  try {
    a = ojson::parse(old_text);
  } catch (const ojson::exception&) {
    return "the stored manifest is unreadable";
  }
  b = ojson::parse(new_text);
  std::vector<std::string> changed;
  for (const auto& [k, v] : b.items()) {
    if (!a.contains(k) || a[k] != v)
      changed.push_back(k == "base_scenario" ? "the base scenario" : k);
  }
  for (const auto& [k, v] : a.items()) {
    if (!b.contains(k)) changed.push_back(k);  // e.g. a sweep taken out
  }
  std::string s;
  for (std::size_t i = 0; i < changed.size(); ++i) s += (i ? ", " : "") + changed[i];
  return s.empty() ? "nothing" : s;
}

}  // namespace

std::vector<FlightRecord> run_campaign_in_memory(const campaign::Campaign& c, int jobs,
                                                 bool quiet) {
  const study::CampaignPlan plan(c);
  Progress progress(plan.units() * static_cast<std::int64_t>(c.controllers.size()), 0, quiet, 1);
  std::vector<FlightRecord> out = study::run_campaign_in_memory(
      c, jobs,
      quiet ? study::CampaignProgress() : [&](std::size_t, std::size_t) { progress.tick(); });
  progress.finish();
  return out;
}

void write_campaign_outputs(const fs::path& dir, const campaign::Campaign& c,
                            const std::vector<FlightRecord>& records, bool plots) {
  report::write_campaign_outputs(dir, c, records, plots, &std::cerr);
}

int cmd_campaign(const CampaignArgs& a) {
  const MpiRanks ranks;  // MPI only under a launcher (app/mpi_ranks.hpp)
  const campaign::Campaign c = campaign::parse_campaign(
      [&] {
        std::error_code ec;
        if (!fs::is_regular_file(a.file, ec)) throw InputError(a.file, "", "no such campaign file");
        return read_text(a.file);
      }(),
      a.file, a.sets, /*validate_flights=*/false);
  const std::size_t nc = c.controllers.size();
  // The work: (sweep point, flight, controller); unit u is flight u mod flights at point
  // u div flights (without sweeps, u is the flight).
  const study::CampaignPlan plan(c);
  const std::int64_t units = plan.units();
  auto unit_of = [&](const FlightRecord& r) { return plan.unit_of(r); };
  const fs::path out =
      a.out.empty() ? fs::path("results") / fs::path(a.file).stem() : fs::path(a.out);
  const bool root = ranks.rank() == 0;

  // Every flight's scenario must be valid before any flight starts; the first bad flight
  // (by index) is reported, whatever the thread count.
  study::validate_units(plan, a.jobs);

  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec || !fs::is_directory(out)) {
    throw InputError("--out " + out.string(), "", "cannot create the directory");
  }
  const fs::path manifest = out / "campaign.manifest.json";
  std::vector<fs::path> partials;
  for (const auto& e : fs::directory_iterator(out, ec)) {
    const std::string n = e.path().filename().string();
    if (n.starts_with("flights.partial") && n.ends_with(".jsonl")) partials.push_back(e.path());
  }
  std::sort(partials.begin(), partials.end());
  if (a.resume) {
    if (!fs::exists(manifest)) {
      throw InputError("--resume", "", fmt::format("{} holds no campaign to resume", out.string()));
    }
    const std::string old = read_text(manifest);
    if (old != c.manifest) {
      throw InputError("--resume", "",
                       fmt::format("{} holds a different campaign (changed: {}); run it without "
                                   "--resume into another --out",
                                   out.string(), manifest_change(old, c.manifest)));
    }
  } else if (!partials.empty()) {
    throw InputError("--out " + out.string(), "",
                     "holds an unfinished campaign: add --resume to continue it, or choose "
                     "another --out");
  }
  // Finished flights from earlier sessions (a truncated last line is the kill's mark).
  std::map<std::pair<std::int64_t, std::string>, FlightRecord> done;  // (unit, controller)
  for (const fs::path& p : partials) {
    std::istringstream in(read_text(p));
    for (std::string line; std::getline(in, line);) {
      FlightRecord r;
      if (parse_record(line, r) && unit_of(r) >= 0) done[{unit_of(r), r.controller}] = r;
    }
  }
  if (root) write_file_atomic(manifest, c.manifest);
  ranks.barrier();
  // This rank's share of the remaining work: flights i with i mod size == rank.
  std::vector<std::int64_t> todo;
  for (std::int64_t i = ranks.rank(); i < units; i += ranks.size()) {
    bool all = true;
    for (const std::string& ctl : c.controllers) all = all && done.count({i, ctl}) > 0;
    if (!all) todo.push_back(i);
  }
  const auto total = units * static_cast<std::int64_t>(nc);
  if (root && !a.quiet) {
    std::cerr << fmt::format(
        "campaign: {} flights{} × {} controllers = {} runs of {} s ({} already done) into {}{}\n",
        c.flights,
        c.sweeps.empty() ? std::string() : fmt::format(" × {} sweep values", plan.points().size()),
        nc, total, c.duration, done.size(), out.string(),
        ranks.size() > 1 ? fmt::format(" on {} MPI ranks", ranks.size()) : std::string());
  }
  const fs::path part_path = out / partial_name(ranks);
  // A torn last line (a kill mid-write) is ended first, so the next record starts clean.
  const std::string before = read_text(part_path);
  std::FILE* part = std::fopen(part_path.c_str(), "ab");
  if (part == nullptr) {
    throw InputError("--out " + out.string(), "", "cannot write the flight record");
  }
  if (!before.empty() && before.back() != '\n') std::fputc('\n', part);
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  std::vector<std::string> mine;  // records finished by this rank in this session
  Progress progress(total, static_cast<std::int64_t>(done.size()) / ranks.size(), a.quiet || !root,
                    ranks.size());
  study::DoneSet skip;
  for (const auto& [key, r] : done) skip.insert(key);
  study::fly_units(plan, todo, {a.jobs, &skip, &g_stop, !a.no_lanes}, [&](const FlightRecord& r) {
    const std::string line = record_json(r);
    std::fputs((line + "\n").c_str(), part);
    std::fflush(part);
    mine.push_back(line);
    progress.tick();
  });
  progress.finish();
  std::fclose(part);
  const bool stopped = ranks.any(g_stop.load());
  if (stopped) {
    if (root) {
      std::cerr << fmt::format(
          "campaign: interrupted; the finished flights are kept in {}. Resume with:\n"
          "  quadtwist campaign {} --out {} --resume\n",
          out.string(), a.file, out.string());
    }
    return 130;
  }
  // Memory: one copy of the records at a time (the lines are freed as they are parsed, the
  // records are moved into flight order), about 2 KB per run.
  std::vector<std::string> gathered = ranks.gather_lines(std::move(mine));
  if (!root) return kExitOk;
  for (std::string& line : gathered) {
    FlightRecord r;
    if (parse_record(line, r) && unit_of(r) >= 0) done[{unit_of(r), r.controller}] = std::move(r);
    std::string().swap(line);
  }
  std::vector<std::string>().swap(gathered);
  std::vector<FlightRecord> records;
  records.reserve(static_cast<std::size_t>(total));
  for (std::int64_t i = 0; i < units; ++i) {
    for (const std::string& ctl : c.controllers) {
      const auto it = done.find({i, ctl});
      if (it == done.end()) {
        throw std::runtime_error(
            fmt::format("flight {} ({}) is missing from the records", i % c.flights, ctl));
      }
      records.push_back(std::move(it->second));
    }
  }
  decltype(done)().swap(done);
  write_campaign_outputs(out, c, records, !a.no_plots);
  // Complete: the record has served; the outputs hold everything it did.
  for (const auto& e : fs::directory_iterator(out, ec)) {
    const std::string n = e.path().filename().string();
    if (n.starts_with("flights.partial") && n.ends_with(".jsonl")) fs::remove(e.path(), ec);
  }
  if (!a.quiet) {
    for (const study::FlightStats& s : controller_stats(c, records)) {
      fmt::print(
          "  {:<7} success {:>5.1f} % (95 % CI {:.1f}–{:.1f} %), {} diverged, median "
          "steady RMSE {:.4g} m\n",
          s.controller, 100.0 * static_cast<double>(s.successes) / static_cast<double>(s.flights),
          100.0 * s.wilson.low, 100.0 * s.wilson.high, s.divergences, s.rmse_median);
    }
    fmt::print("campaign: {} runs; report {}\n", records.size(), (out / "report.md").string());
  }
  const html::ReportResult page =
      write_html_safe(out, a.no_html);  // rank 0 only (the others returned)
  if (!a.quiet) print_html_line(page);
  return kExitOk;
}

}  // namespace quadtwist::app
