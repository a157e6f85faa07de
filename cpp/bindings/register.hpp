#pragma once

#include <pybind11/pybind11.h>

#include <string>

#include "acoga/params.hpp"

namespace acoga::bindings {
void register_grid(pybind11::module_& m);
void register_planners(pybind11::module_& m);
void register_dynamic(pybind11::module_& m);
// A preset's values with Python's overrides set through the parameter table, validated.
Params params_from(const std::string& preset_name, const pybind11::dict& overrides);
}
