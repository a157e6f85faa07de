// Moving C++ vectors into numpy arrays without copying element by element.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <utility>
#include <vector>

namespace acoga::bindings {

namespace py = pybind11;

// The array takes ownership of the vector's buffer through a capsule.
template <class T>
py::array_t<T> to_numpy(std::vector<T>&& v) {
  auto* owner = new std::vector<T>(std::move(v));
  py::capsule free_when_done(owner, [](void* p) { delete static_cast<std::vector<T>*>(p); });
  return py::array_t<T>({static_cast<py::ssize_t>(owner->size())}, {sizeof(T)}, owner->data(),
                        free_when_done);
}

// Marks an array read-only: views on a result or a grid must not change what they view.
inline py::array read_only(py::array a) {
  a.attr("setflags")(py::arg("write") = false);
  return a;
}

}  // namespace acoga::bindings
