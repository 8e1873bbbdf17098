// quadtwist compare — every controller on the identical scenario (issue: baselines).
#include <fmt/format.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <atomic>
#include <cmath>
#include <fstream>
#include <iostream>
#include <limits>
#include <mutex>
#include <nlohmann/json.hpp>
#include <sstream>

#include "commands.hpp"
#include "quadtwist/io/plot.hpp"
#include "quadtwist/io/results.hpp"
#include "quadtwist/io/run_output.hpp"

namespace quadtwist::app {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;  // columns keep the order they are written in

std::string read_text_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

int thread_count(int jobs) {
  const int cores = tbb::this_task_arena::max_concurrency();
  return jobs > 0 ? std::min(jobs, cores) : cores;  // more threads than cores buys nothing
}

void run_all(std::vector<RunRecord>& runs, bool timeseries, int jobs) {
  const int threads = thread_count(jobs);
  std::atomic<int> done{0};
  std::mutex io;
  tbb::task_arena arena(threads);
  arena.execute([&] {
    tbb::parallel_for(std::size_t{0}, runs.size(), [&](std::size_t i) {
      RunRecord& r = runs[i];
      r.result = run_and_write(r.loaded, r.dir, timeseries, &r.windows);
      const int n = ++done;
      std::lock_guard lock(io);
      std::cerr << fmt::format("  [{}/{}] {:<28} {}\n", n, runs.size(), r.label,
                               r.result.status == RunStatus::kOk
                                   ? std::string("ok")
                                   : fmt::format("diverged at t = {:.3f} s", r.result.diverged_at));
    });
  });
}

std::uintmax_t thin_timeseries(const std::vector<fs::path>& dirs, int every) {
  if (every <= 1) return 0;
  std::uintmax_t saved = 0;
  for (const fs::path& d : dirs) {
    const fs::path csv = d / "timeseries.csv";
    std::error_code ec;
    const std::uintmax_t before = fs::file_size(csv, ec);
    if (ec) continue;  // a run without a series
    std::ifstream in(csv, std::ios::binary);
    std::string out, line;
    out.reserve(before / static_cast<std::uintmax_t>(every) + 4096);
    long long row = -1;  // the header is row -1
    while (std::getline(in, line)) {
      if (row < 0 || row % every == 0) {
        out += line;
        out += '\n';
      }
      ++row;
    }
    write_file_atomic(csv, out);
    saved += before - out.size();
  }
  return saved;
}

std::uintmax_t drop_figure_extras(const std::vector<fs::path>& dirs) {
  std::uintmax_t saved = 0;
  for (const fs::path& d : dirs) {
    std::error_code ec;
    if (!fs::is_directory(d / "figures", ec)) continue;
    std::vector<fs::path> doomed;
    for (const auto& e : fs::directory_iterator(d / "figures", ec)) {
      const std::string name = e.path().filename().string();
      const bool svg = e.path().extension() == ".svg";
      const bool data =
          (e.path().extension() == ".csv" &&
           (name.find("_data") != std::string::npos || name.starts_with("plot_data"))) ||
          e.path().extension() == ".dat";
      if (svg || data) doomed.push_back(e.path());
    }
    for (const fs::path& p : doomed) {
      saved += fs::file_size(p, ec);
      fs::remove(p, ec);
    }
  }
  return saved;
}

double steady_rmse_norm(const RunRecord& r) {
  const RunMetrics& m = r.result.metrics;
  if (r.result.status != RunStatus::kOk || m.steady_samples == 0) {
    return std::numeric_limits<double>::infinity();
  }
  return std::sqrt(m.axes[0].rmse_steady * m.axes[0].rmse_steady +
                   m.axes[1].rmse_steady * m.axes[1].rmse_steady +
                   m.axes[2].rmse_steady * m.axes[2].rmse_steady);
}

namespace {

json row_json(const RunRecord& r) {
  const RunMetrics& m = r.result.metrics;
  auto opt = [](const std::optional<double>& v) { return v ? json(*v) : json(nullptr); };
  json j;
  j["label"] = r.label;
  j["scenario"] = r.scenario;
  j["controller"] = std::string(to_string(r.loaded.scenario.controller.type));
  j["status"] = r.result.status == RunStatus::kOk ? "ok" : "diverged";
  j["diverged_at"] = r.result.status == RunStatus::kOk ? json(nullptr) : json(r.result.diverged_at);
  j["settling_time"] = opt(m.settling_time);
  j["rise_time"] = opt(m.rise_time);
  const double rn = steady_rmse_norm(r);
  j["rmse_steady_norm"] = std::isfinite(rn) ? json(rn) : json(nullptr);
  for (int i = 0; i < 6; ++i) {
    const std::string a(kAxisNames[static_cast<std::size_t>(i)]);
    const AxisMetrics& ax = m.axes[static_cast<std::size_t>(i)];
    j["rmse_" + a] = ax.rmse;
    j["rmse_steady_" + a] = m.steady_samples > 0 ? json(ax.rmse_steady) : json(nullptr);
    j["iae_" + a] = ax.iae;
  }
  for (int u = 0; u < 4; ++u) {
    const std::string n = fmt::format("u{}", u + 1);
    j["chattering_" + n] = m.chattering[u];
    j["energy_" + n] = m.energy[u];
    j["hf_fraction_" + n] = m.hf_fraction ? json((*m.hf_fraction)[u]) : json(nullptr);
  }
  j["lambda1_final_max"] = r.result.has_gains ? json(m.lambda1_final.maxCoeff()) : json(nullptr);
  j["events_thrust_floor"] = r.result.events.thrust_floor;
  j["events_asin_clamp"] = r.result.events.asin_clamp;
  j["dir"] = r.dir.string();
  return j;
}

std::string cell(const json& v, const char* f = "{:.4g}") {
  if (v.is_null()) return "—";
  if (v.is_number_float()) return fmt::format(fmt::runtime(f), v.get<double>());
  if (v.is_number()) return fmt::format("{}", v.get<long long>());
  return v.get<std::string>();
}

}  // namespace

void write_comparison(const fs::path& dir, const std::string& title,
                      const std::vector<RunRecord>& runs) {
  json rows = json::array();
  for (const RunRecord& r : runs) rows.push_back(row_json(r));
  // CSV: the row fields in a fixed order.
  std::vector<std::string> keys;
  for (const auto& [k, v] : rows.front().items()) keys.push_back(k);
  std::string csv;
  for (std::size_t i = 0; i < keys.size(); ++i) csv += (i ? "," : "") + keys[i];
  csv += "\n";
  for (const json& row : rows) {
    for (std::size_t i = 0; i < keys.size(); ++i) {
      const json& v = row[keys[i]];
      std::string s;
      if (v.is_null()) {
        s = "";
      } else if (v.is_number_float()) {
        s = fmt::format("{}", v.get<double>());
      } else if (v.is_number()) {
        s = fmt::format("{}", v.get<long long>());
      } else {
        s = v.get<std::string>();
      }
      if (s.find_first_of(",\"\n") != std::string::npos) {  // RFC 4180 quoting
        std::string q = "\"";
        for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
        s = q + "\"";
      }
      csv += (i ? "," : "") + s;
    }
    csv += "\n";
  }
  write_file_atomic(dir / "comparison.csv", csv);
  json doc;
  doc["title"] = title;
  doc["rows"] = rows;
  write_file_atomic(dir / "comparison.json",
                    doc.dump(2, ' ', false, json::error_handler_t::replace) + "\n");
  std::string md = fmt::format("# {}\n\n", title);
  md +=
      "| run | status | settling [s] | rise [s] | steady RMSE ‖e_p‖ [m] | chattering u1 [N/s] | "
      "u2 [N·m/s] | u3 | u4 | HF>50 Hz u1 | final max λ1 | thrust-floor events |\n";
  md += "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const json& row : rows) {
    const std::string status =
        row["status"] == "ok"
            ? std::string("ok")
            : fmt::format("diverged at {:.3f} s", row["diverged_at"].get<double>());
    md += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n",
                      cell(row["label"]), status, cell(row["settling_time"], "{:.3f}"),
                      cell(row["rise_time"], "{:.3f}"), cell(row["rmse_steady_norm"], "{:.3g}"),
                      cell(row["chattering_u1"]), cell(row["chattering_u2"]),
                      cell(row["chattering_u3"]), cell(row["chattering_u4"]),
                      cell(row["hf_fraction_u1"], "{:.3f}"), cell(row["lambda1_final_max"]),
                      cell(row["events_thrust_floor"]));
  }
  md +=
      "\nDefinitions: docs/metrics.md. Settling: first t after which ‖e_p‖ ≤ settle_band to the "
      "end; "
      "steady RMSE over t ≥ steady_after; chattering: total variation per second; HF: share of "
      "the input's variance above the high-pass cut-off.\n";
  write_file_atomic(dir / "comparison.md", md);
}

std::vector<std::string> plot_comparison_safe(const fs::path& dir, const std::string& prefix,
                                              const std::string& title,
                                              const std::vector<RunRecord>& runs) {
  std::vector<ComparedRun> cr;
  for (const RunRecord& r : runs) {
    const RunMetrics& m = r.result.metrics;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double rn = steady_rmse_norm(r);
    cr.push_back({r.label,
                  r.colour_key.empty() ? std::string(to_string(r.loaded.scenario.controller.type))
                                       : r.colour_key,
                  r.dir, m.settling_time.value_or(nan), std::isfinite(rn) ? rn : nan,
                  m.chattering[0], m.chattering[1]});
  }
  try {
    plot_comparison(dir, prefix, title, cr);
  } catch (const PlotError& e) {
    std::cerr << "warning: no comparison figures: " << e.what() << "\n";
    return {};
  }
  std::vector<std::string> stems;
  for (const char* s : {"trajectory3d", "position", "error", "inputs", "inputs_zoom", "metrics"}) {
    stems.push_back(prefix + "_" + s);
  }
  return stems;
}

bool plot_runs_parallel(const std::vector<const RunRecord*>& runs, int jobs) {
  const int threads = thread_count(jobs);
  std::atomic<bool> all{true};
  tbb::task_arena arena(threads);
  arena.execute([&] {
    tbb::parallel_for(std::size_t{0}, runs.size(), [&](std::size_t i) {
      if (!plot_run_safe(runs[i]->dir)) all = false;
    });
  });
  return all;
}

bool plot_runs_parallel(const std::vector<RunRecord>& runs, int jobs) {
  std::vector<const RunRecord*> p;
  for (const RunRecord& r : runs) p.push_back(&r);
  return plot_runs_parallel(p, jobs);
}

bool plot_run_safe(const fs::path& dir) {
  try {
    plot_run(dir);
    return true;
  } catch (const PlotError& e) {
    std::cerr << "warning: no figures for " << dir.string() << ": " << e.what() << "\n";
    return false;
  }
}

int cmd_compare(const CompareArgs& a) {
  const LoadedScenario base = load_scenario(a.scenario, a.sets);
  std::vector<RunRecord> runs;
  const fs::path out =
      a.out.empty() ? fs::path("results") / ("compare-" + base.name) : fs::path(a.out);
  for (const std::string& c : a.controllers) {
    RunRecord r;
    r.label = c;
    r.scenario = base.name;
    r.loaded = base;
    // Same as --set controller.type=C: every controller's keys live in the scenario (SPEC §9).
    if (c == "astsmc") {
      r.loaded.scenario.controller.type = ControllerType::kAstsmc;
    } else if (c == "stsmc") {
      r.loaded.scenario.controller.type = ControllerType::kStsmc;
    } else if (c == "smc") {
      r.loaded.scenario.controller.type = ControllerType::kSmc;
    } else if (c == "pid") {
      r.loaded.scenario.controller.type = ControllerType::kPid;
    } else {
      throw BadInput{fmt::format(
          "--controllers: unknown controller '{}' (allowed: astsmc, stsmc, smc, pid)", c)};
    }
    for (const RunRecord& prev : runs) {
      if (prev.label == c) throw BadInput{fmt::format("--controllers: '{}' is given twice", c)};
    }
    r.dir = out / c;
    runs.push_back(std::move(r));
  }
  if (runs.empty()) throw BadInput{"--controllers: give at least one controller"};
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec || !fs::is_directory(out)) {
    throw BadInput{fmt::format("--out {}: cannot create the directory", out.string())};
  }
  std::cerr << fmt::format("compare: {} controllers on {}\n", runs.size(), base.name);
  run_all(runs, !a.no_timeseries, a.jobs);
  const std::string title = fmt::format("{}: controller comparison", base.name);
  write_comparison(out, title, runs);
  if (!a.no_plots && !a.no_timeseries) {
    std::cerr << "compare: drawing figures\n";
    plot_runs_parallel(runs, a.jobs);
    plot_comparison_safe(out, "compare", title, runs);
  }
  fmt::print("{}", read_text_file(out / "comparison.md"));
  fmt::print(
      "\nwrote {}/{{comparison.csv, comparison.json, comparison.md{}}} and one folder per "
      "controller\n",
      out.string(), a.no_plots || a.no_timeseries ? "" : ", figures/");
  return kExitOk;
}

}  // namespace quadtwist::app
