// quadtwist — claim 6 of `reproduce`: the robustness campaign and its verdicts
// (study/reproduce_claim6.hpp, docs/campaigns.md).
#include "quadtwist/study/reproduce_claim6.hpp"

#include <fmt/format.h>

#include <sstream>
#include <utility>

#include "quadtwist/study/campaign_run.hpp"
#include "study_files.hpp"

namespace quadtwist::study {

std::string_view to_string(Claim6Verdict v) noexcept {
  switch (v) {
    case Claim6Verdict::kHolds:
      return "holds";
    case Claim6Verdict::kDoesNotHold:
      return "does not hold";
    case Claim6Verdict::kInconclusive:
      return "inconclusive";
  }
  return "inconclusive";
}

Claim6Verdict claim6_verdict(const FlightStats& s) noexcept {
  if (s.wilson.low >= kClaim6Required) return Claim6Verdict::kHolds;
  if (s.wilson.high < kClaim6Required) return Claim6Verdict::kDoesNotHold;
  return Claim6Verdict::kInconclusive;
}

std::string realistic_uncertainty_yaml(int indent) {
  // campaigns/realistic.yaml: `campaign:` at column 0, `  vary:` at 2, its keys at 4.
  std::istringstream in(kRealisticCampaign);
  std::string line, out;
  bool inside = false;
  while (std::getline(in, line)) {
    const std::size_t hash = line.find(" #");
    if (hash != std::string::npos) line.erase(hash);
    while (!line.empty() && line.back() == ' ') line.pop_back();
    const std::size_t lead = line.find_first_not_of(' ');
    if (lead == std::string::npos || line[lead] == '#') continue;  // blank or a comment line
    if (line.substr(lead) == "vary:" && lead == 2) {
      inside = true;
      out += std::string(static_cast<std::size_t>(indent), ' ') + "vary:\n";
      continue;
    }
    if (!inside) continue;
    if (lead <= 2) break;
    out += std::string(static_cast<std::size_t>(indent) + lead - 2, ' ') + line.substr(lead) + '\n';
  }
  return out;
}

std::string claim6_campaign_text(std::int64_t flights, const std::string& controllers) {
  return fmt::format(
             "campaign:\n"
             "  base: paper-realistic\n"
             "  flights: {}\n"
             "  seed: 2026\n"
             "  controllers: [{}]\n",
             flights, controllers) +
         realistic_uncertainty_yaml(2) + "  success: {steady_rmse_p: 0.05, max_tilt_deg: 60}\n";
}

Claim6Study claim6_study(campaign::Campaign law, std::vector<campaign::FlightRecord> law_records,
                         campaign::Campaign others,
                         std::vector<campaign::FlightRecord> others_records) {
  Claim6Study s;
  s.flights = law.flights;
  s.law = std::move(law);
  s.others = std::move(others);
  s.law_records = std::move(law_records);
  s.others_records = std::move(others_records);
  s.stats = controller_stats(s.law, s.law_records);
  s.stats[0].controller = "astsmc, the paper's law";
  for (FlightStats f : controller_stats(s.others, s.others_records)) {
    if (f.controller == "astsmc") f.controller = "astsmc, dead band";
    s.stats.push_back(f);
  }
  s.verdict = claim6_verdict(s.stats[0]);
  s.dead_band_verdict = claim6_verdict(s.stats[1]);
  return s;
}

Claim6Study reproduce_claim6(const ReproduceOptions& o, const LogFn& log) {
  std::vector<std::string> law_sets = o.sets;
  law_sets.push_back("controller.adaptation=paper");
  law_sets.push_back("controller.mu=0");
  campaign::Campaign law = campaign::parse_campaign(
      claim6_campaign_text(o.flights, "astsmc"), "reproduce claim 6 (the paper's law)", law_sets);
  campaign::Campaign others = campaign::parse_campaign(
      claim6_campaign_text(o.flights, "astsmc, stsmc, smc, pid"), "reproduce claim 6", o.sets);
  log(fmt::format("reproduce: claim 6, a campaign of {} flights × 5 controllers", o.flights));
  std::vector<campaign::FlightRecord> law_records = run_campaign_in_memory(law, o.jobs);
  std::vector<campaign::FlightRecord> others_records = run_campaign_in_memory(others, o.jobs);
  return claim6_study(std::move(law), std::move(law_records), std::move(others),
                      std::move(others_records));
}

}  // namespace quadtwist::study
