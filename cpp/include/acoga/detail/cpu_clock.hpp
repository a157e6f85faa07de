// The CPU time of the calling thread: unlike wall time, unaffected by other work on the machine.
#pragma once

#include <chrono>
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

// Wall and thread CPU time from its making.
struct Stopwatch {
  std::chrono::steady_clock::time_point wall0 = std::chrono::steady_clock::now();
  double cpu0 = thread_cpu_seconds();
  double seconds() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count(); }
  double cpu_seconds() const { return thread_cpu_seconds() - cpu0; }
};

}  // namespace acoga::detail
