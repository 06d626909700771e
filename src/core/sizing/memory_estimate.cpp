// The memory available to the process and the memory budget check (see memory_estimate.hpp).
// Linux: the limits from getrlimit, the process's sizes from /proc/self/statm, MemAvailable from
// /proc/meminfo. Elsewhere only the resource limits count.
#include "sizing/memory_estimate.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace hymesh {

namespace {

// Total virtual size and data size (bytes) of this process, from /proc/self/statm.
bool process_sizes(double& virtual_bytes, double& data_bytes) {
  std::ifstream in("/proc/self/statm");
  unsigned long long size = 0, resident = 0, shared = 0, text = 0, lib = 0, data = 0;
  if (!(in >> size >> resident >> shared >> text >> lib >> data)) return false;
  const double page = double(sysconf(_SC_PAGESIZE));
  virtual_bytes = double(size) * page;
  data_bytes = double(data) * page;
  return true;
}

std::optional<double> mem_available() {
  std::ifstream in("/proc/meminfo");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("MemAvailable:", 0) != 0) continue;
    std::istringstream fields(line.substr(13));
    double kib = 0;
    if (fields >> kib) return kib * 1024.0;
  }
  return std::nullopt;
}

}  // namespace

AvailableMemory available_memory() {
  AvailableMemory out;
  auto take = [&](double v) { out.address_space = out.address_space ? std::min(*out.address_space, v) : v; };
  double virtual_bytes = 0, data_bytes = 0;
  const bool sizes = process_sizes(virtual_bytes, data_bytes);
  rlimit lim{};
  if (getrlimit(RLIMIT_AS, &lim) == 0 && lim.rlim_cur != RLIM_INFINITY)
    take(std::max(0.0, double(lim.rlim_cur) - (sizes ? virtual_bytes : 0.0)));
  if (getrlimit(RLIMIT_DATA, &lim) == 0 && lim.rlim_cur != RLIM_INFINITY)
    take(std::max(0.0, double(lim.rlim_cur) - (sizes ? data_bytes : 0.0)));
  out.resident = mem_available();
  return out;
}

void enforce_memory_budget(const Domain& d, double elements, const BytesPerElement& bytes_per_element,
                           const AvailableMemory& available) {
  constexpr double kMiB = 1024.0 * 1024.0;
  auto check = [&](const std::optional<double>& have, double per_element, const char* what) {
    const double need = elements * per_element;
    if (!have || !(need > *have)) return;
    char buf[320];
    std::snprintf(buf, sizeof buf,
                  "density: about %.3g elements need about %.0f MiB (%.0f bytes each), more than the %.0f MiB "
                  "available (%s); use a larger h",
                  elements, need / kMiB, per_element, *have / kMiB, what);
    throw OutOfMemoryError(d.source_file + ": " + buf);
  };
  check(available.address_space, bytes_per_element.address_space, "under ulimit -v / ulimit -d");
  check(available.resident, bytes_per_element.resident, "MemAvailable");
}

ElementEstimate enforce_run_budget(const Domain& d, double max_elements, const BytesPerElement& bytes_per_element) {
  const ElementEstimate est = enforce_element_budget(d, max_elements);
  enforce_memory_budget(d, est.elements, bytes_per_element);
  return est;
}

}  // namespace hymesh
