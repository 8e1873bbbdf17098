// quadtwist Python module — campaign() and tune(): the library's experiment layer.
#pragma once

#include <pybind11/pybind11.h>

namespace quadtwist::python {

namespace py = pybind11;

/// See the docstrings in module.cpp.
py::object campaign_run(const py::object& source, const py::object& set, int jobs);
py::object falsify_run(const py::object& source, const py::object& jobs);
py::object tune_run(const py::object& source, const py::object& budget,
                    const py::object& controllers, int jobs, const py::object& set);

/// quadtwist.CampaignResult and quadtwist.TuneResult.
void bind_studies(py::module_& m);

}  // namespace quadtwist::python
