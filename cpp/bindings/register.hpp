#pragma once

#include <pybind11/pybind11.h>

namespace acoga::bindings {
void register_grid(pybind11::module_& m);
void register_planners(pybind11::module_& m);
void register_dynamic(pybind11::module_& m);
}
