// quadtwist Python module — quadtwist.Controller (controller.cpp).
#pragma once

#include <pybind11/pybind11.h>

namespace quadtwist::python {

void bind_controller(pybind11::module_& m);

}  // namespace quadtwist::python
