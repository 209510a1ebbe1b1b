#pragma once
// The process's peak resident set so far, in bytes (the benchmarks' memory figure).
#include <sys/resource.h>

namespace annsph::bench {

inline double max_rss_bytes() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return 1024.0 * static_cast<double>(u.ru_maxrss);  // Linux: kilobytes
}

}  // namespace annsph::bench
