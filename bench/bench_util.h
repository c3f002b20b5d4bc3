// Small helpers shared by the benchmark programs: wall-clock timing, order statistics, file
// sizes and the peak resident memory of this process. Benchmarks only: never used by the
// libraries (which read no clock).
#pragma once

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <string>
#include <sys/stat.h>
#include <time.h>
#include <vector>

namespace biped::bench {

/// Seconds of wall-clock time (steady clock) since an arbitrary origin.
inline double now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

/// CPU seconds used by this thread (CLOCK_THREAD_CPUTIME_ID): less sensitive than wall time to
/// other processes competing for the cores (they do not add to it, though they still share the
/// caches), so the benchmarks print both.
inline double thread_cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

/// The q-quantile (q in [0, 1]) of `values`, sorted ascending, by the nearest-rank rule; NaN
/// when empty.
inline double quantile_sorted(const std::vector<double>& values, double q) {
  if (values.empty()) return std::nan("");
  const double rank = std::ceil(q * static_cast<double>(values.size()));
  const std::size_t i = rank < 1.0 ? 0 : static_cast<std::size_t>(rank) - 1;
  return values[std::min(i, values.size() - 1)];
}

/// Size of a file in bytes, -1 when it cannot be read.
inline long long file_size_bytes(const std::string& path) {
  struct stat st {};
  if (stat(path.c_str(), &st) != 0) return -1;
  return static_cast<long long>(st.st_size);
}

/// A field of /proc/self/status in kB (e.g. "VmHWM", the peak resident set), -1 if absent.
inline long long proc_status_kb(const std::string& field) {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line)) {
    if (line.compare(0, field.size() + 1, field + ":") == 0) {
      return std::stoll(line.substr(field.size() + 1));
    }
  }
  return -1;
}

/// The 1-minute load average (from /proc/loadavg), -1 if unreadable: printed with every result
/// because the figures depend on what else the machine is doing.
inline double load_average_1min() {
  std::ifstream in("/proc/loadavg");
  double l = -1.0;
  in >> l;
  return l;
}

}  // namespace biped::bench
