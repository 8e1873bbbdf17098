// report.html of an output folder (docs/report-html.md): finds what the folder holds,
// embeds it compactly and writes the page (page.cpp) next to the folder's other outputs.
#include "quadtwist/html/report.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <ostream>
#include <sstream>
#include <system_error>

#include "csv.hpp"
#include "page.hpp"
#include "quadtwist/html/encode.hpp"
#include "quadtwist/html/markdown.hpp"
#include "quadtwist/io/scenario_io.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace quadtwist::html {

namespace {

constexpr const char* kLibrary = "plotly.min.js";

/// The columns a run's page plots (docs/report-html.md#what-the-page-shows); the others in
/// timeseries.csv (velocities, measured state, allocation) stay in the CSV.
const std::vector<std::string>& run_columns() {
  static const std::vector<std::string> cols = [] {
    std::vector<std::string> c = {"t",   "x",     "y",   "z",     "x_d",     "y_d",   "z_d",
                                  "phi", "theta", "psi", "phi_d", "theta_d", "psi_d", "u1",
                                  "u2",  "u3",    "u4",  "e_p",   "tilt_deg"};
    for (const char* a : {"x", "y", "z", "phi", "theta", "psi"}) c.push_back(std::string("s_") + a);
    for (const char* l : {"lambda1_", "lambda2_"})
      for (const char* a : {"x", "y", "z", "phi", "theta", "psi"}) c.push_back(std::string(l) + a);
    for (const char* f : {"f1", "f2", "f3", "f4", "wind_x", "wind_y", "wind_z"}) c.push_back(f);
    return c;
  }();
  return cols;
}

std::string read_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

json read_json(const fs::path& file) {
  try {
    return json::parse(read_text(file));
  } catch (const json::exception& e) {
    throw InputError(file.string(), "", fmt::format("not valid JSON ({})", e.what()));
  }
}

std::string rel(const fs::path& p, const fs::path& root) {
  const std::string r = p.lexically_relative(root).generic_string();
  return r == "." ? std::string() : r;
}

/// Output subfolders, depth-first in name order, skipping figures/, worst/ and assets/.
void walk(const fs::path& dir, int depth, std::vector<fs::path>& out) {
  out.push_back(dir);
  if (depth >= 4) return;
  std::vector<fs::path> subs;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    if (!e.is_directory(ec)) continue;
    const std::string n = e.path().filename().string();
    if (n == "figures" || n == "worst" || n == "assets" || n.starts_with('.')) continue;
    subs.push_back(e.path());
  }
  std::sort(subs.begin(), subs.end());
  for (const auto& s : subs) walk(s, depth + 1, out);
}

std::string g(double v) { return std::isfinite(v) ? fmt::format("{:.4g}", v) : "—"; }
std::string gj(const json& v) {
  return v.is_number() ? g(v.get<double>()) : (v.is_null() ? "—" : v.dump());
}

/// The run's status line and its metrics as Markdown (a run folder has no report.md).
std::string run_summary_markdown(const json& s, const std::string& title) {
  std::string md = "# " + title + "\n\n";
  md += fmt::format("Controller `{}`, scenario `{}` ({}), {} samples.\n\n",
                    s.value("controller", "?"), s.value("scenario_name", "?"),
                    s.value("source", "?"), s.value("samples_run", json(0)).dump());
  if (s.value("status", "") == "ok") {
    md += "Status: **ok**.\n\n";
  } else if (s.contains("divergence") && s["divergence"].is_object()) {
    md += fmt::format("Status: **diverged** at t = {} s: {}.\n\n", gj(s["divergence"]["time"]),
                      s["divergence"].value("reason", ""));
  }
  if (!s.contains("metrics") || !s["metrics"].is_object()) return md;
  const json& m = s["metrics"];
  if (m.contains("axes") && m["axes"].is_object()) {
    md += "| axis | RMSE | steady RMSE | IAE | ITAE | max abs steady | settling time [s] |\n";
    md += "|---|---|---|---|---|---|---|\n";
    for (const char* a : {"x", "y", "z", "phi", "theta", "psi"}) {
      if (!m["axes"].contains(a)) continue;
      const json& ax = m["axes"][a];
      md += fmt::format("| {} | {} | {} | {} | {} | {} | {} |\n", a, gj(ax.value("rmse", json())),
                        gj(ax.value("rmse_steady", json())), gj(ax.value("iae", json())),
                        gj(ax.value("itae", json())), gj(ax.value("max_abs_steady", json())),
                        gj(ax.value("settling_time", json())));
    }
    md += "\n";
  }
  md += "| metric | value |\n|---|---|\n";
  for (const auto& [k, v] : m.items()) {
    if (k == "axes") continue;
    if (v.is_object()) {
      for (const auto& [k2, v2] : v.items()) {
        if (v2.is_object()) {
          for (const auto& [k3, v3] : v2.items())
            md += fmt::format("| {} {} {} | {} |\n", k, k2, k3, gj(v3));
        } else {
          md += fmt::format("| {} {} | {} |\n", k, k2, gj(v2));
        }
      }
    } else {
      md += fmt::format("| {} | {} |\n", k, gj(v));
    }
  }
  md += "\nDefinitions of the metrics: docs/metrics.md.\n";
  return md;
}

json run_entry(const fs::path& dir, const fs::path& root) {
  json r;
  const std::string d = rel(dir, root);
  r["dir"] = d;
  r["name"] = d.empty() ? dir.filename().string() : d;
  if (fs::exists(dir / "summary.json")) {
    const json s = read_json(dir / "summary.json");
    r["controller"] = s.value("controller", "");
    std::string status = s.value("status", "");
    if (s.contains("divergence") && s["divergence"].is_object())
      status += fmt::format(" at t = {} s: {}", gj(s["divergence"]["time"]),
                            s["divergence"].value("reason", ""));
    r["status"] = status;
  }
  std::vector<std::string> found;
  auto cols = detail::read_csv_columns(dir / "timeseries.csv", run_columns(), found);
  json enc = json::object();
  std::size_t n = 0;
  for (const auto& name : found) {
    const auto& v = cols[name];
    n = std::max(n, v.size());
    // Gains of a controller without λ are empty: leave them out.
    if (std::none_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); })) continue;
    enc[name] = encode_float32(v);
  }
  r["n"] = n;
  r["cols"] = std::move(enc);
  return r;
}

/// A campaign folder: flights.csv as text columns (the drawn values exactly as written, so
/// the page's `quadtwist run` commands reproduce the flights), the by-key bins and the
/// worst/ files.
json campaign_entry(const fs::path& dir, const fs::path& root) {
  json c;
  c["dir"] = rel(dir, root);
  const auto t = detail::read_csv_text(dir / "flights.csv");
  json s = fs::exists(dir / "summary.json") ? read_json(dir / "summary.json") : json::object();
  const json meta = s.value("campaign", json::object());
  c["base"] = meta.value("base", "");
  c["sets"] = meta.value("sets", json::array());
  json vary = json::array();
  if (meta.contains("vary") && meta["vary"].is_object())
    for (const auto& [k, v] : meta["vary"].items()) vary.push_back(k);
  // The drawn columns are those between `seed` and `status` (docs/campaigns.md#flightscsv),
  // plus the sweep columns when present.
  json drawn = json::array();
  const int seed_col = t.column("seed"), status_col = t.column("status");
  if (seed_col >= 0 && status_col > seed_col)
    for (int i = seed_col + 1; i < status_col; ++i)
      drawn.push_back(t.header[static_cast<std::size_t>(i)]);
  c["drawn"] = drawn;
  c["vary"] = vary;
  json cols = json::object();
  for (std::size_t i = 0; i < t.header.size(); ++i) {
    const std::string& h = t.header[i];
    const bool keep =
        h == "flight" || h == "controller" || h == "seed" || h == "status" || h == "success" ||
        h == "steady_rmse_p" || h == "rmse_p" || h == "max_tilt_deg" || h == "chattering_u2" ||
        h == "diverged_at" || h == "sweep" || h == "sweep_value" || h.starts_with("success_") ||
        (i > static_cast<std::size_t>(seed_col) && i < static_cast<std::size_t>(status_col));
    if (!keep) continue;
    json col = json::array();
    for (const auto& row : t.rows) col.push_back(row[i]);
    cols[h] = std::move(col);
  }
  c["columns"] = std::move(cols);
  json by_key = json::object();
  if (s.contains("controllers") && s["controllers"].is_object()) {
    for (const auto& [ctrl, v] : s["controllers"].items()) {
      if (v.contains("by_key")) by_key[ctrl] = v["by_key"];
    }
  }
  c["by_key"] = std::move(by_key);
  json worst = json::array();
  std::error_code ec;
  if (fs::is_directory(dir / "worst", ec)) {
    for (const auto& e : fs::recursive_directory_iterator(dir / "worst", ec))
      if (e.path().extension() == ".yaml") worst.push_back(rel(e.path(), root));
  }
  c["worst"] = std::move(worst);
  if (fs::exists(dir / "envelope.csv")) {
    const auto env = detail::read_csv_text(dir / "envelope.csv");
    json e = json::object();
    for (std::size_t i = 0; i < env.header.size(); ++i) {
      json col = json::array();
      for (const auto& row : env.rows) col.push_back(row[i]);
      e[env.header[i]] = std::move(col);
    }
    c["envelope"] = std::move(e);
  }
  return c;
}

std::string detect_kind(const fs::path& dir) {
  if (fs::exists(dir / "flights.csv")) return "campaign";
  if (fs::exists(dir / "history.csv") && fs::is_directory(dir / "counterexamples"))
    return "falsify";
  if (fs::exists(dir / "history.csv") || fs::exists(dir / "tuned.yaml")) return "tune";
  if (fs::exists(dir / "report.md") && fs::is_directory(dir / "runs")) return "reproduce";
  if (fs::exists(dir / "comparison.csv") || fs::exists(dir / "comparison.json")) return "compare";
  if (fs::exists(dir / "timeseries.csv") || fs::exists(dir / "summary.json")) return "run";
  return "";
}

bool copy_if_changed(const fs::path& from, const fs::path& to) {
  std::error_code ec;
  if (fs::exists(to, ec) && fs::file_size(to, ec) == fs::file_size(from, ec)) return true;
  fs::create_directories(to.parent_path(), ec);
  fs::copy_file(from, to, fs::copy_options::overwrite_existing, ec);
  return !ec;
}

std::atomic<bool> g_warned{false};

}  // namespace

fs::path find_assets() {
  std::vector<fs::path> candidates;
  if (const char* env = std::getenv("QUADTWIST_ASSETS")) {
    candidates.emplace_back(env);
  } else {
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    if (!ec) {
      candidates.push_back(exe.parent_path() / "assets");
      candidates.push_back(exe.parent_path().parent_path() / "share" / "quadtwist" / "assets");
    }
#ifdef QUADTWIST_BUILD_ASSETS
    candidates.emplace_back(QUADTWIST_BUILD_ASSETS);
#endif
#ifdef QUADTWIST_INSTALL_ASSETS
    candidates.emplace_back(QUADTWIST_INSTALL_ASSETS);
#endif
  }
  for (const auto& c : candidates) {
    std::error_code ec;
    if (fs::is_regular_file(c / kLibrary, ec)) return c;
  }
  return {};
}

ReportResult write_report(const fs::path& dir_in, std::ostream* warn) {
  std::error_code ec;
  if (!fs::is_directory(dir_in, ec)) throw InputError(dir_in.string(), "", "not a directory");
  const fs::path dir = fs::absolute(dir_in).lexically_normal();
  const std::string kind = detect_kind(dir);
  if (kind.empty()) {
    throw InputError(dir_in.string(), "",
                     "not a quadtwist output folder (no timeseries.csv, summary.json, "
                     "comparison.csv, flights.csv, history.csv or report.md)");
  }
  PageData page;
  page.kind = kind;
  page.title = fmt::format("quadtwist {} — {}", kind, dir.filename().string());
  json data;
  data["kind"] = kind;
  data["title"] = page.title;
  json runs = json::array(), campaigns = json::array();
  std::vector<fs::path> dirs;
  walk(dir, 0, dirs);
  for (const auto& d : dirs) {
    if (fs::exists(d / "timeseries.csv")) runs.push_back(run_entry(d, dir));
    if (fs::exists(d / "flights.csv")) campaigns.push_back(campaign_entry(d, dir));
  }
  // A falsification's worst points, flown again (docs/falsify.md#outputs): its runs.
  if (kind == "falsify" && fs::is_directory(dir / "worst", ec)) {
    std::vector<fs::path> worst;
    for (const auto& e : fs::directory_iterator(dir / "worst", ec)) {
      if (fs::exists(e.path() / "timeseries.csv")) worst.push_back(e.path());
    }
    std::sort(worst.begin(), worst.end());
    for (const auto& d : worst) runs.push_back(run_entry(d, dir));
  }
  data["runs"] = std::move(runs);
  data["campaigns"] = std::move(campaigns);
  if (fs::exists(dir / "history.csv")) {
    const auto h = detail::read_csv_text(dir / "history.csv");
    json cols = json::object();
    for (std::size_t i = 0; i < h.header.size(); ++i) {
      json col = json::array();
      for (const auto& row : h.rows) col.push_back(row[i]);
      cols[h.header[i]] = std::move(col);
    }
    data["history"] = std::move(cols);
  }
  if (kind == "falsify" && fs::exists(dir / "summary.json"))
    data["falsify"] = read_json(dir / "summary.json");
  // The Markdown report of the folder (report.md, or comparison.md of a compare), else the
  // run's summary.
  std::string md;
  if (fs::exists(dir / "report.md")) {
    md = read_text(dir / "report.md");
  } else if (fs::exists(dir / "comparison.md")) {
    md = read_text(dir / "comparison.md");
  } else if (fs::exists(dir / "summary.json")) {
    md = run_summary_markdown(read_json(dir / "summary.json"), page.title);
  }
  page.report_html = markdown_to_html(md);
  // Links to the nested Markdown reports (campaigns inside tune and reproduce folders).
  for (const auto& d : dirs) {
    if (d == dir) continue;
    for (const char* f : {"report.md", "comparison.md"})
      if (fs::exists(d / f)) page.nested_reports.push_back(rel(d / f, dir));
  }

  ReportResult result;
  result.kind = kind;
  result.html = dir / "report.html";
  const fs::path assets = find_assets();
  if (!assets.empty()) {
    result.plotting = copy_if_changed(assets / kLibrary, dir / "assets" / kLibrary);
    if (fs::exists(assets / "LICENSE-plotly.txt"))
      copy_if_changed(assets / "LICENSE-plotly.txt", dir / "assets" / "LICENSE-plotly.txt");
  }
  // A folder whose assets/ already holds the library (an earlier report) keeps its plots.
  if (!result.plotting) result.plotting = fs::is_regular_file(dir / "assets" / kLibrary, ec);
  if (!result.plotting && warn != nullptr && !g_warned.exchange(true)) {
    *warn << "warning: report.html: plotting library assets/" << kLibrary
          << " not found (install npm and run 'bash scripts/setup.sh', then rebuild); the "
             "page has the report's text and tables but no plots\n";
  }
  // Without the library the page has no <script src>: nothing to fail to load.
  if (result.plotting) page.library = std::string("assets/") + kLibrary;
  page.data_json = data.dump();
  const std::string html = render_page(page);
  // Write beside, then rename: a reader never sees a half-written page.
  const fs::path tmp = dir / fmt::format(".report.html.{}.tmp", ::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << html;
    if (!out) {
      out.close();
      std::error_code ignored;
      fs::remove(tmp, ignored);
      throw InputError(tmp.string(), "", "cannot write");
    }
  }
  std::error_code rename_ec;
  fs::rename(tmp, result.html, rename_ec);
  if (rename_ec) {  // e.g. a directory named report.html: no temporary left behind
    std::error_code ignored;
    fs::remove(tmp, ignored);
    throw InputError(result.html.string(), "", "cannot write: " + rename_ec.message());
  }
  result.bytes = html.size();
  return result;
}

}  // namespace quadtwist::html
