// quadtwist — a resolved scenario as YAML (io/scenario_io.hpp `to_yaml`): every key, in the
// order `quadtwist show` prints it, re-runnable.
#include <fmt/format.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <string_view>

#include "../detail/yaml_reader.hpp"
#include "quadtwist/io/presets.hpp"
#include "quadtwist/io/scenario_io.hpp"
#include "quadtwist/io/schema.hpp"
#include "scenario_faults.hpp"
#include "scenario_layers.hpp"

namespace quadtwist {

using namespace detail;

// Printing --------------------------------------------------------------------------------

namespace {

std::string num(double v) { return fmt::format("{}", v); }

template <int N>
std::string list(const Eigen::Matrix<double, N, 1>& v) {
  std::string s = "[";
  for (int i = 0; i < N; ++i) s += (i ? ", " : "") + num(v[i]);
  return s + "]";
}

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char ch : s) {
    if (ch == '"' || ch == '\\') out += '\\';
    if (ch == '\n') {
      out += "\\n";
      continue;
    }
    out += ch;
  }
  return out + "\"";
}

std::string vehicle_block(const VehicleParams& v) {
  return fmt::format("mass: {}, drag: {}, rot_drag: {}, inertia: {}, gravity: {}", num(v.mass),
                     num(v.drag), num(v.rot_drag), list<3>(v.inertia), num(v.gravity));
}

}  // namespace

std::string to_yaml(const Scenario& sc) {
  std::string y;
  auto line = [&y](const std::string& s) { y += s + "\n"; };
  if (!sc.name.empty()) line("name: " + quoted(sc.name));
  if (!sc.description.empty()) line("description: " + quoted(sc.description));
  line("duration: " + num(sc.duration));
  line("sample_time: " + num(sc.sample_time));
  line(fmt::format("substeps: {}", sc.substeps));
  line(fmt::format("vehicle: {{{}, coupling: {}}}", vehicle_block(sc.vehicle),
                   sc.coupling == Coupling::kAttitude ? "attitude" : "none"));
  const InitialState& is = sc.initial_state;
  line(fmt::format("initial_state: {{position: {}, velocity: {}, attitude: {}, rates: {}}}",
                   list<3>(is.position), list<3>(is.velocity), list<3>(is.attitude),
                   list<3>(is.rates)));
  const ReferenceParams& r = sc.reference;
  line("reference:");
  switch (r.type) {
    case ReferenceType::kHelix:
      line("  type: helix");
      line("  center: " + list<2>(r.center));
      line("  radius: " + num(r.radius));
      line("  omega: " + num(r.omega));
      line("  z0: " + num(r.z0));
      line("  climb_rate: " + num(r.climb_rate));
      break;
    case ReferenceType::kLemniscate:
      line("  type: lemniscate");
      line("  center: " + list<2>(r.center));
      line("  amplitude: " + num(r.amplitude));
      line("  omega: " + num(r.omega));
      line("  z0: " + num(r.z0));
      break;
    case ReferenceType::kSetpoint:
      line("  type: setpoint");
      line("  position: " + list<3>(r.position));
      break;
  }
  if (r.yaw.type == YawType::kConstant) {
    line(fmt::format("  yaw: {{type: constant, value: {}}}", num(r.yaw.value)));
  } else {
    line(fmt::format("  yaw: {{type: sine, offset: {}, amplitude: {}, omega: {}}}",
                     num(r.yaw.offset), num(r.yaw.amplitude), num(r.yaw.omega)));
  }
  if (sc.disturbance.empty()) {
    line("disturbance: []");
  } else {
    line("disturbance:");
    for (const DisturbanceTerm& t : sc.disturbance) {
      if (t.type == DisturbanceType::kSine) {
        line(fmt::format("  - {{type: sine, amplitude: {}, omega: {}, phase: {}, offset: {}}}",
                         list<6>(t.amplitude), list<6>(t.omega), list<6>(t.phase),
                         list<6>(t.offset)));
      } else {
        std::string off;
        if (t.t_off.allFinite()) {
          off = ", t_off: " + list<6>(t.t_off);
        } else if (t.t_off.array().isFinite().any()) {
          off = ", t_off: [";
          for (int a = 0; a < 6; ++a) {
            off += (a ? ", " : "") +
                   (std::isfinite(t.t_off[a]) ? num(t.t_off[a]) : std::string("null"));
          }
          off += "]";
        }
        line(fmt::format("  - {{type: step, offset: {}, t_on: {}{}}}", list<6>(t.offset),
                         list<6>(t.t_on), off));
      }
    }
  }
  const ControllerParams& c = sc.controller;
  line("controller:");
  line(fmt::format("  type: {}", to_string(c.type)));
  line(fmt::format("  model: {{{}}}", vehicle_block(c.model)));
  // Every key is written, also those of the other controller types (docs/scenario-reference.md
  // keeps them), so
  // `--controller OTHER` on this file runs with the same gains as on the original.
  line("  # sliding-mode family (astsmc, stsmc, smc): surface, eqs. (8)-(9)");
  line("  alpha1: " + num(c.alpha1));
  line("  beta1: " + list<6>(c.beta1));
  line("  beta2: " + list<6>(c.beta2));
  line("  beta3: " + list<6>(c.beta3));
  line("  # astsmc (docs/controller.md)");
  line("  omega1: " + list<6>(c.omega1));
  line("  gamma1: " + list<6>(c.gamma1));
  line("  chi: " + list<6>(c.chi));
  line("  epsilon: " + list<6>(c.epsilon));
  line("  lambda1_init: " + list<6>(c.lambda1_init));
  line("  mu: " + list<6>(c.mu));
  line(fmt::format("  adaptation: {}", to_string(c.adaptation)));
  line("  lambda1_min: " + list<6>(c.lambda1_min));
  line("  eta: " + list<6>(c.eta));
  line(fmt::format("  switching_form: {}",
                   c.switching_form == SwitchingForm::kIntegral ? "integral" : "literal"));
  line("  dual_layer:  # adaptation: dual_layer (docs/controller.md#dual-layer)");
  line("    a0: " + list<6>(c.dual_layer.a0));
  line("    l_init: " + list<6>(c.dual_layer.l_init));
  line("    alpha: " + num(c.dual_layer.alpha));
  line("    margin: " + list<6>(c.dual_layer.margin));
  line("    tau: " + num(c.dual_layer.tau));
  line("    r0: " + list<6>(c.dual_layer.r0));
  line("    gamma: " + list<6>(c.dual_layer.gamma));
  line("    l_min: " + list<6>(c.dual_layer.l_min));
  line("    l_max: " + list<6>(c.dual_layer.l_max));
  line("    r_max: " + list<6>(c.dual_layer.r_max));
  line("  barrier:  # adaptation: barrier (docs/controller.md#barrier)");
  line("    a0: " + list<6>(c.barrier.a0));
  line("    l_init: " + list<6>(c.barrier.l_init));
  line("    width: " + list<6>(c.barrier.width));
  line("    l_floor: " + list<6>(c.barrier.l_floor));
  line("    k_reach: " + list<6>(c.barrier.k_reach));
  line("    l_max: " + list<6>(c.barrier.l_max));
  line("  # stsmc (docs/controller.md)");
  line("  lambda1: " + list<6>(c.lambda1));
  line("  lambda2: " + list<6>(c.lambda2));
  line("  # smc (docs/controller.md)");
  line("  k: " + list<6>(c.k));
  line("  boundary_layer: " + list<6>(c.boundary_layer));
  line("  # pid (docs/controller.md)");
  line("  kp: " + list<6>(c.kp));
  line("  ki: " + list<6>(c.ki));
  line("  kd: " + list<6>(c.kd));
  line("  # attitude-command path (docs/controller.md), all controllers");
  line(fmt::format("  command_filter: {{omega_n: {}, zeta: {}}}", num(c.command_filter.omega_n),
                   num(c.command_filter.zeta)));
  line("  thrust_floor: " + num(c.thrust_floor));
  line(c.max_tilt > 0.0 ? "  max_tilt: " + num(c.max_tilt) : "  max_tilt: null  # none");
  line(fmt::format("  anti_windup: {}  # all controllers (docs/controller.md#anti-windup)",
                   c.anti_windup == AntiWindup::kFreeze ? "freeze" : "none"));
  line(fmt::format("metrics: {{steady_after: {}, settle_band: {}, hf_cutoff: {}}}",
                   num(sc.metrics.steady_after), num(sc.metrics.settle_band),
                   num(sc.metrics.hf_cutoff)));
  line(fmt::format("output: {{decimation: {}}}", sc.decimation));
  y += layers_yaml(sc);
  y += faults_yaml(sc);
  return y;
}

}  // namespace quadtwist
