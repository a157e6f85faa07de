// The private extension module acoga._core. It only registers; the bindings live beside it and
// the public API is the Python package around it.
#include <pybind11/pybind11.h>

#include "acoga/error.hpp"
#include "acoga/version.hpp"
#include "register.hpp"

namespace py = pybind11;

PYBIND11_MODULE(_core, m) {
  m.doc() = "acoga's compiled core (private: use the acoga package)";
  m.attr("__version__") = acoga::version;
  // InvalidArgument and ParseError derive from std::invalid_argument, which pybind11 already
  // turns into ValueError; FileNotFound needs its own mapping.
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const acoga::FileNotFound& e) {
      PyErr_SetString(PyExc_FileNotFoundError, e.what());
    }
  });
  acoga::bindings::register_grid(m);
  acoga::bindings::register_planners(m);
}
