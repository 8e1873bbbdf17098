// quadtwist — the comparison table of several runs (report/comparison.hpp).
#include "quadtwist/report/comparison.hpp"

#include <fmt/format.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <optional>

#include "quadtwist/io/results.hpp"
#include "quadtwist/requirements/robustness_json.hpp"

namespace quadtwist::report {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;  // columns keep the order they are written in
using study::RunRecord;
using study::steady_rmse_norm;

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
  // docs/requirements.md#outputs: each requirement's robustness (columns after the others).
  for (const RequirementResult& q : r.result.requirements) {
    j["rho_" + q.name] = requirements::robustness_json<json>(q.robustness);
  }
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
  for (const auto& [k, v] : rows.front().items()) {
    if (!k.starts_with("rho_")) keys.push_back(k);
  }
  for (const RequirementResult& q : runs.front().result.requirements)
    keys.push_back("rho_" + q.name);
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

}  // namespace quadtwist::report
