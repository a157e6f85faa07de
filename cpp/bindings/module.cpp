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
  // The core's exceptions become the package's error classes (acoga/errors.py documents and
  // re-exports them), so that one `except acoga.Error` catches every bad input. Error is a
  // ValueError, as InvalidArgument was before; a missing file is also a FileNotFoundError.
  // pybind11 tries the most recently registered translator first: ParseError, a kind of
  // InvalidArgument, is registered after it.
  auto& error = py::register_exception<acoga::InvalidArgument>(m, "Error", PyExc_ValueError);
  py::register_exception<acoga::ParseError>(m, "FileFormatError", error);
  py::register_exception<acoga::FileNotFound>(
      m, "MissingFileError", py::make_tuple(error, py::handle(PyExc_FileNotFoundError)));
  acoga::bindings::register_grid(m);
  acoga::bindings::register_planners(m);
  acoga::bindings::register_dynamic(m);
}
