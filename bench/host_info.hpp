// What a benchmark record says about where and when it ran.
#pragma once

#include <unistd.h>

#include <ctime>
#include <fstream>
#include <string>

#if __has_include("acoga_git_commit.h")
#include "acoga_git_commit.h"  // generated at every build by bench/git_commit.cmake
#endif

namespace acoga::bench {

inline std::string host_name() {
  char buf[256] = {};
  return gethostname(buf, sizeof buf - 1) == 0 ? std::string(buf) : "unknown";
}

inline std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      if (colon != std::string::npos) return line.substr(line.find_first_not_of(' ', colon + 1));
    }
  return "unknown";
}

inline std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

inline const char* git_commit() {
#ifdef ACOGA_GIT_COMMIT
  return ACOGA_GIT_COMMIT;
#else
  return "unknown";
#endif
}

}  // namespace acoga::bench
