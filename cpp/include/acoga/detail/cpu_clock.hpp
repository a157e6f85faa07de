// The CPU time of the calling thread: unlike wall time, unaffected by other work on the machine.
#pragma once

#include <ctime>
#include <limits>

namespace acoga::detail {

inline double thread_cpu_seconds() noexcept {
#if defined(CLOCK_THREAD_CPUTIME_ID)
  timespec t{};
  if (clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t) == 0) return double(t.tv_sec) + double(t.tv_nsec) * 1e-9;
#endif
  return std::numeric_limits<double>::quiet_NaN();
}

}  // namespace acoga::detail
