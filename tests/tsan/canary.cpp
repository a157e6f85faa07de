// A deliberate data race in a module of its own, loaded into the same Python as the TSan build of
// acoga._core: tests/run_all.sh requires it to be reported, which proves that ThreadSanitizer is
// live in that process and that its silence about acoga._core means something.
#include <pybind11/pybind11.h>

#include <thread>

namespace {
long race() {
  long counter = 0;
  auto bump = [&counter] {
    for (int i = 0; i < 1000; ++i) counter = counter + 1;
  };
  std::thread a(bump), b(bump);
  a.join();
  b.join();
  return counter;
}
}  // namespace

PYBIND11_MODULE(tsan_canary, m) { m.def("race", &race, pybind11::call_guard<pybind11::gil_scoped_release>()); }
