#include "quadtwist/io/presets.hpp"

namespace quadtwist {

namespace {

// docs/scenario-reference.md#presets.
#define QUADTWIST_PAPER_WIND_BODY                                                       \
  "controller: {adaptation: shtessel, mu: 0.05, model: {drag: 0.02, rot_drag: 0.02}}\n" \
  "vehicle: {drag: 0.4, rot_drag: 0.02}\n"                                              \
  "wind:\n"                                                                             \
  "  mean: [2, 0, 0]\n"                                                                 \
  "  gusts: [{t_start: 8, rise: 1, hold: 2, fall: 1, amplitude: [0, 3, 0]}]\n"          \
  "  turbulence: {model: dryden, w20: 15.43, altitude: 3}\n"                            \
  "seed: 1\n"

constexpr const char* kPaperWind = "name: paper-wind\n" QUADTWIST_PAPER_WIND_BODY;
constexpr const char* kPaperRealistic = "name: paper-realistic\n" QUADTWIST_PAPER_WIND_BODY
                                        "actuators: {model: rotors}\n"
                                        "sensors: {model: noisy}\n";
// docs/realistic-world.md#faults: paper-realistic with rotor 2 at 70 % from t = 5 s.
constexpr const char* kPaperRotorFault =
    "name: paper-rotor-fault\n" QUADTWIST_PAPER_WIND_BODY
    "actuators: {model: rotors}\n"
    "sensors: {model: noisy}\n"
    "faults: [{type: rotor, rotor: 2, effectiveness: 0.7, t_start: 5.0}]\n";
#undef QUADTWIST_PAPER_WIND_BODY

}  // namespace

const std::vector<Preset>& presets() {
  static const std::vector<Preset> kPresets = {
      {"paper",
       "the paper's setup with every default (docs/scenario-reference.md): astsmc, adaptation "
       "paper, coupling attitude (diverges near t = 15.4 s, docs/cascade-finding.md)",
       "name: paper\n"},
      {"paper-eq1",
       "paper with vehicle.coupling: none, eq. (1) read literally (what the paper's figures "
       "can show)",
       "name: paper-eq1\nvehicle: {coupling: none}\n"},
      {"paper-deadband",
       "paper with adaptation: shtessel, mu: 0.05 (the dead-band fix, docs/controller.md)",
       "name: paper-deadband\ncontroller: {adaptation: shtessel, mu: 0.05}\n"},
      {"paper-wind",
       "paper-deadband in moderate Dryden turbulence, a 2 m/s mean wind and a 3 m/s gust at "
       "t = 8 s, with a real rotor drag (0.4) the controller does not know (it believes 0.02)",
       kPaperWind},
      {"paper-realistic",
       "paper-wind flown through four rotors (PX4 allocation, 50 ms motor lag) and noisy, "
       "delayed sensors",
       kPaperRealistic},
      {"paper-rotor-fault",
       "paper-realistic with rotor 2 (front right) delivering 70 % of its thrust from t = 5 s; "
       "the controller is not told (docs/realistic-world.md#faults)",
       kPaperRotorFault},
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
