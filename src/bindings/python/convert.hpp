// quadtwist Python module — conversions between Python objects and the library's: scenario
// sources (preset, file, dict), --set lists, YAML and JSON as Python objects, numpy arrays.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <optional>
#include <string>
#include <vector>

#include "quadtwist/io/scenario_io.hpp"
#include "quadtwist/reference/reference.hpp"
#include "quadtwist/types.hpp"

namespace quadtwist::python {

namespace py = pybind11;

/// `set`: None, one "KEY=VALUE" string, or a sequence of them.
std::vector<std::string> to_strings(const py::object& set,
                                    const char* what =
                                        "set: expected a list of 'KEY=VALUE' "
                                        "strings");

/// A dict as scenario (or campaign, tuning) text: JSON is YAML.
std::string dict_to_yaml(const py::dict& d);

/// A scenario from a preset name, a file path or a dict, with the CLI's --set and
/// --controller (same validation, same messages).
LoadedScenario load_source(const py::object& source, const py::object& set,
                           const std::optional<std::string>& controller);

/// A path-like or str source as a file path; nullopt for anything else.
std::optional<std::string> path_of(const py::object& source);

py::object json_loads(const std::string& text);

/// The resolved scenario as a dict, in the order `quadtwist show` prints it.
py::object scenario_dict(const Scenario& sc);

/// A 1-D float64 array that owns `v` (no copy of the data).
py::array_t<double> to_numpy(std::vector<double>&& v);

template <class V>
py::array_t<double> small_array(const V& v) {
  py::array_t<double> a(static_cast<py::ssize_t>(v.size()));
  auto m = a.mutable_unchecked<1>();
  for (py::ssize_t i = 0; i < m.shape(0); ++i) m(i) = v[static_cast<Eigen::Index>(i)];
  return a;
}

py::array_t<double> nan_array(py::ssize_t n);

/// A fixed-size vector from anything numpy can turn into a 1-D float array of n values.
template <int N>
Eigen::Matrix<double, N, 1> to_vec(const py::handle& h, const char* what, const char* order) {
  auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(h);
  if (!a || a.ndim() != 1 || a.size() != N) {
    throw py::value_error(std::string(what) + ": expected " + std::to_string(N) + " numbers " +
                          order);
  }
  Eigen::Matrix<double, N, 1> v;
  const double* p = a.data();
  for (int i = 0; i < N; ++i) v[i] = p[i];
  return v;
}

double to_double(const py::handle& h, const char* what);

/// A reference sample as the dict Controller.compute takes.
py::dict reference_dict(const ReferenceSample& r);

}  // namespace quadtwist::python
