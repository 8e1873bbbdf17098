// quadtwist Python module — quadtwist.Controller: the scenario's control law stepped from a
// Python plant (docs/python.md).
#include "controller.hpp"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <memory>
#include <optional>
#include <string>

#include "convert.hpp"
#include "quadtwist/control/controller.hpp"
#include "quadtwist/reference/reference.hpp"

namespace quadtwist::python {

namespace {

/// The control law of a scenario, stepped by the caller (docs/model.md#discrete-time-execution
/// steps 2–4 and 7).
class PyController {
 public:
  PyController(const py::object& source, const py::object& set,
               const std::optional<std::string>& controller)
      : ls_(load_source(source, set, controller)),
        ctrl_(make_controller(ls_.scenario.controller)) {}

  void reset() {
    ctrl_->reset();
    computed_ = false;
  }

  ReferenceSample reference_of(const py::object& ref, double t) const {
    if (ref.is_none()) return evaluate_reference(ls_.scenario.reference, t);
    if (py::isinstance<py::dict>(ref)) {
      ReferenceSample r;
      bool have_pos = false, have_psi = false;
      for (const auto& [key_h, value] : ref.cast<py::dict>()) {
        const std::string key = py::str(key_h).cast<std::string>();
        if (key == "pos") {
          r.pos = to_vec<3>(value, "ref.pos", "(x, y, z)");
          have_pos = true;
        } else if (key == "vel") {
          r.vel = to_vec<3>(value, "ref.vel", "(vx, vy, vz)");
        } else if (key == "acc") {
          r.acc = to_vec<3>(value, "ref.acc", "(ax, ay, az)");
        } else if (key == "psi") {
          r.psi = to_double(value, "ref.psi");
          have_psi = true;
        } else if (key == "dpsi") {
          r.dpsi = to_double(value, "ref.dpsi");
        } else if (key == "ddpsi") {
          r.ddpsi = to_double(value, "ref.ddpsi");
        } else {
          throw py::value_error("ref." + key +
                                ": unknown key (allowed: pos, vel, acc, psi, dpsi, ddpsi)");
        }
      }
      if (!have_pos || !have_psi) {
        throw py::value_error(
            "ref: needs at least 'pos' and 'psi' (vel, acc, dpsi, ddpsi default to 0)");
      }
      return r;
    }
    if (py::hasattr(ref, "__float__")) {
      return evaluate_reference(ls_.scenario.reference, to_double(ref, "ref"));
    }
    throw py::type_error("ref: expected a dict {pos, vel, acc, psi, dpsi, ddpsi} or a time");
  }

  py::dict compute(double t, const py::handle& x_h, const py::object& ref) {
    const Vec12 x =
        to_vec<12>(x_h, "x", "(x, y, z, phi, theta, psi, vx, vy, vz, dphi, dtheta, dpsi)");
    const ReferenceSample r = reference_of(ref, t);
    ctrl_->compute(t, x, r, out_);
    computed_ = true;
    py::dict d;
    const Vec4 u(out_.input.u1, out_.input.torque[0], out_.input.torque[1], out_.input.torque[2]);
    d["u"] = small_array(u);
    d["force"] = small_array(out_.input.force);
    d["desired"] = small_array(out_.desired);
    d["desired_rate"] = small_array(out_.desired_rate);
    d["phi_raw"] = out_.phi_raw;
    d["theta_raw"] = out_.theta_raw;
    d["s"] = ctrl_->has_surface() ? small_array(out_.s) : nan_array(6);
    d["lambda1"] = ctrl_->has_gains() ? small_array(out_.lambda1) : nan_array(6);
    d["lambda2"] = ctrl_->has_gains() ? small_array(out_.lambda2) : nan_array(6);
    return d;
  }

  void advance(bool saturated) {
    if (!computed_) throw py::value_error("advance(): call compute() first");
    ctrl_->advance(ls_.scenario.sample_time, saturated);
    computed_ = false;
  }

  [[nodiscard]] const LoadedScenario& loaded() const noexcept { return ls_; }
  [[nodiscard]] const quadtwist::Controller& law() const noexcept { return *ctrl_; }

 private:
  LoadedScenario ls_;
  std::unique_ptr<quadtwist::Controller> ctrl_;
  ControlOutput out_;
  bool computed_ = false;
};

}  // namespace

void bind_controller(py::module_& m) {
  py::class_<PyController>(m, "Controller", R"doc(The scenario's control law, stepped from your
own plant: at each sample call compute(t, x, ref), apply out['u'] (u1 total thrust, u2..u4
body torques) over one sample_time, then advance(). Only the law runs here: the scenario's
plant, disturbances, wind, rotors and sensors do not apply (x is what the law sees).)doc")
      .def(py::init<const py::object&, const py::object&, const std::optional<std::string>&>(),
           py::arg("source"), py::arg("set") = py::none(), py::arg("controller") = py::none())
      .def("reset", &PyController::reset,
           "Back to the initial state (integrals, z, lambda1, command filter, events).")
      .def(
          "compute", &PyController::compute, py::arg("t"), py::arg("x"),
          py::arg("ref") = py::none(),
          R"doc(Steps 2-4 of the sample loop (docs/architecture.md) at sample time t. x: 12 numbers (x, y, z, phi, theta, psi,
vx, vy, vz, dphi, dtheta, dpsi). ref: a dict {pos, vel, acc, psi, dpsi, ddpsi}, or a time at
which the scenario's reference is evaluated, or None (= t). Returns a dict of numpy arrays:
u (u1..u4), force (the floored u_x, u_y, u_z; what coupling: none applies), desired
(x_d, y_d, z_d, phi_d, theta_d, psi_d), desired_rate, s, lambda1, lambda2 (NaN where the
controller has none) and the floats phi_raw, theta_raw.)doc")
      .def("advance", &PyController::advance, py::arg("saturated") = false,
           R"doc(Step 7 of the sample loop: forward-Euler update of every controller state by
sample_time, with the values of the last compute(). saturated: your allocator could not
deliver the last u (a rotor command left its limits); with controller.anti_windup: freeze such
a sample, or one whose eq. (2) guards engaged, leaves the integrators and adaptive gains
unchanged (docs/controller.md#anti-windup).)doc")
      .def(
          "reference",
          [](const PyController& c, double t) {
            return reference_dict(evaluate_reference(c.loaded().scenario.reference, t));
          },
          py::arg("t"), "The scenario's reference at time t, as the dict compute() takes.")
      .def_property_readonly(
          "scenario", [](const PyController& c) { return scenario_dict(c.loaded().scenario); },
          "the resolved scenario as a dict")
      .def_property_readonly(
          "sample_time", [](const PyController& c) { return c.loaded().scenario.sample_time; },
          "Ts [s]")
      .def_property_readonly(
          "type",
          [](const PyController& c) {
            return std::string(to_string(c.loaded().scenario.controller.type));
          },
          "controller type")
      .def_property_readonly(
          "has_surface", [](const PyController& c) { return c.law().has_surface(); },
          "whether s is meaningful")
      .def_property_readonly(
          "has_gains", [](const PyController& c) { return c.law().has_gains(); },
          "whether lambda1, lambda2 are meaningful")
      .def_property_readonly(
          "lambda1", [](const PyController& c) { return small_array(c.law().lambda1()); },
          "lambda1 after the last update")
      .def_property_readonly(
          "lambda2", [](const PyController& c) { return small_array(c.law().lambda2()); },
          "lambda2 after the last update")
      .def_property_readonly(
          "events",
          [](const PyController& c) {
            const auto& e = c.law().events();
            py::dict d;
            d["thrust_floor"] = e.thrust_floor;
            d["asin_clamp"] = e.asin_clamp;
            d["max_tilt_phi"] = e.max_tilt_phi;
            d["max_tilt_theta"] = e.max_tilt_theta;
            return d;
          },
          "event counts since the last reset (thrust floor, asin clamp, max tilt)");
}

}  // namespace quadtwist::python
