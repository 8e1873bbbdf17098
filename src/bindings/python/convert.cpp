// quadtwist Python module — conversions (convert.hpp).
#include "convert.hpp"

#include <yaml-cpp/yaml.h>

#include "quadtwist/study/controller_name.hpp"

namespace quadtwist::python {

/// `set`: None, one "KEY=VALUE" string, or a sequence of them.
std::vector<std::string> to_strings(const py::object& set, const char* what) {
  std::vector<std::string> out;
  if (set.is_none()) return out;
  if (py::isinstance<py::str>(set)) {
    out.push_back(set.cast<std::string>());
    return out;
  }
  if (!py::isinstance<py::sequence>(set)) throw py::type_error(what);
  for (const py::handle item : set) {
    if (!py::isinstance<py::str>(item)) throw py::type_error(what);
    out.push_back(item.cast<std::string>());
  }
  return out;
}

/// A dict as scenario text: JSON is YAML, and json.dumps prints floats in the shortest form
/// that round-trips. numpy arrays and scalars become lists and numbers; text stays UTF-8
/// (no \u escapes, which YAML would turn into surrogate halves beyond the BMP).
std::string dict_to_yaml(const py::dict& d) {
  const py::cpp_function to_plain([](py::handle o) -> py::object {
    if (py::hasattr(o, "tolist")) return o.attr("tolist")();
    throw py::type_error("scenario dict: cannot represent a value of type " +
                         py::str(py::type::handle_of(o).attr("__name__")).cast<std::string>());
  });
  return py::module_::import("json")
      .attr("dumps")(d, py::arg("default") = to_plain, py::arg("ensure_ascii") = false)
      .cast<std::string>();
}

/// A scenario from a preset name, a file path or a dict, with the CLI's --set and
/// --controller (same validation, same messages).
LoadedScenario load_source(const py::object& source, const py::object& set,
                           const std::optional<std::string>& controller) {
  std::vector<std::string> sets = to_strings(set);
  if (controller) {
    const study::ControllerName n =
        study::parse_controller_name(*controller, "--controller " + *controller, "controller.type");
    for (const std::string& s : n.overrides()) sets.push_back(s);
  }
  if (py::isinstance<py::dict>(source)) {
    LoadedScenario ls;
    ls.source = "<dict>";
    ls.scenario = parse_scenario(dict_to_yaml(source.cast<py::dict>()), ls.source, sets);
    ls.name = ls.scenario.name.empty() ? std::string("dict") : ls.scenario.name;
    ls.scenario.name = ls.name;
    return ls;
  }
  std::string spec;
  if (py::isinstance<py::str>(source)) {
    spec = source.cast<std::string>();
  } else if (py::hasattr(source, "__fspath__")) {
    spec = py::module_::import("os").attr("fspath")(source).cast<std::string>();
  } else {
    throw py::type_error("source: expected a preset name, a scenario file path or a dict");
  }
  return load_scenario(spec, sets);
}

py::object json_loads(const std::string& text) {
  return py::module_::import("json").attr("loads")(text);
}

/// YAML as Python objects, keys in the YAML's order, scalars typed as scenario_json types
/// them (io/results.hpp): a plain scalar that reads whole as an integer or a double is one.
py::object yaml_to_python(const YAML::Node& n) {
  if (n.IsMap()) {
    py::dict d;
    for (const auto& kv : n) d[py::str(kv.first.Scalar())] = yaml_to_python(kv.second);
    return d;
  }
  if (n.IsSequence()) {
    py::list l;
    for (const auto& v : n) l.append(yaml_to_python(v));
    return l;
  }
  if (n.IsNull() || !n.IsDefined()) return py::none();
  const std::string& s = n.Scalar();
  if (n.Tag() != "!") {
    try {
      std::size_t pos = 0;
      const long long i = std::stoll(s, &pos);
      if (pos == s.size()) return py::int_(i);
    } catch (...) {
    }
    try {
      std::size_t pos = 0;
      const double v = std::stod(s, &pos);
      if (pos == s.size()) return py::float_(v);
    } catch (...) {
    }
  }
  return py::str(s);
}

/// The resolved scenario as a dict, in the order `quadtwist show` prints it.
py::object scenario_dict(const Scenario& sc) { return yaml_to_python(YAML::Load(to_yaml(sc))); }

std::optional<std::string> path_of(const py::object& source) {
  if (py::isinstance<py::str>(source)) return source.cast<std::string>();
  if (py::hasattr(source, "__fspath__"))
    return py::module_::import("os").attr("fspath")(source).cast<std::string>();
  return std::nullopt;
}

/// A 1-D float64 array that owns `v` (no copy of the data).
py::array_t<double> to_numpy(std::vector<double>&& v) {
  if (v.empty()) return py::array_t<double>(0);
  auto owned = std::make_unique<std::vector<double>>(std::move(v));
  const auto n = static_cast<py::ssize_t>(owned->size());
  double* data = owned->data();
  py::capsule owner(owned.get(), [](void* p) { delete static_cast<std::vector<double>*>(p); });
  owned.release();  // the capsule owns it now
  return py::array_t<double>(n, data, owner);
}

py::array_t<double> nan_array(py::ssize_t n) {
  py::array_t<double> a(n);
  auto m = a.mutable_unchecked<1>();
  for (py::ssize_t i = 0; i < n; ++i) m(i) = std::numeric_limits<double>::quiet_NaN();
  return a;
}

double to_double(const py::handle& h, const char* what) {
  try {
    return py::float_(py::reinterpret_borrow<py::object>(h)).cast<double>();
  } catch (const py::error_already_set&) {
    throw py::value_error(std::string(what) + ": expected a number");
  }
}

py::dict reference_dict(const ReferenceSample& r) {
  py::dict d;
  d["pos"] = small_array(r.pos);
  d["vel"] = small_array(r.vel);
  d["acc"] = small_array(r.acc);
  d["psi"] = r.psi;
  d["dpsi"] = r.dpsi;
  d["ddpsi"] = r.ddpsi;
  return d;
}

}  // namespace quadtwist::python
