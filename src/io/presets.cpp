#include "quadtwist/io/presets.hpp"

namespace quadtwist {

const std::vector<Preset>& presets() {
  static const std::vector<Preset> kPresets = {
      {"paper",
       "the paper's setup as SPEC §9 resolves it: astsmc, adaptation paper, coupling attitude "
       "(diverges near t = 15.4 s, SPEC §4.3)",
       "name: paper\n"},
      {"paper-eq1",
       "paper with vehicle.coupling: none, eq. (1) read literally (what the paper's figures "
       "can show)",
       "name: paper-eq1\nvehicle: {coupling: none}\n"},
      {"paper-deadband",
       "paper with adaptation: shtessel, mu: 0.05 (the dead-band fix of SPEC §4.3)",
       "name: paper-deadband\ncontroller: {adaptation: shtessel, mu: 0.05}\n"},
  };
  return kPresets;
}

std::optional<Preset> find_preset(std::string_view name) {
  for (const Preset& p : presets()) {
    if (p.name == name) return p;
  }
  return std::nullopt;
}

}  // namespace quadtwist
