// Memory budget: the memory a run will need, from the element estimate (element_estimate.hpp)
// times the bytes an element costs, against the memory the process can still get, so that a run
// that would fail with std::bad_alloc after minutes is refused at once with one clear line.
// Two figures per element, measured on hymesh itself (peak over elements, a uniform square and
// build/pipeline_bench's NACA0012): the resident memory (VmHWM), compared with MemAvailable of
// /proc/meminfo, and the address space (VmPeak: vectors reserve more than they fill), compared
// with the headroom under RLIMIT_AS (ulimit -v) and RLIMIT_DATA (ulimit -d), the limit less the
// process's present size. Batch mode (hymesh mesh): 110-150 resident and 160-215 address-space
// bytes an element from 1M to 4M elements. Stepping mode (narration and checkpoints: steps,
// render, animate, lesson, figures and the viewer): about 1410-1550 of both at 100k-250k.
// A figure that cannot be read does not count.
#pragma once
#include "domain/domain.hpp"
#include "sizing/element_estimate.hpp"
#include <optional>
#include <stdexcept>
#include <string>

namespace hymesh {

struct BytesPerElement {
  double resident = 0, address_space = 0;
};
inline constexpr BytesPerElement kBatchBytesPerElement{150, 220};
inline constexpr BytesPerElement kSteppingBytesPerElement{1600, 2000};

// A run refused before it starts because it would not fit in memory: exit status 5 in the CLI,
// like a std::bad_alloc, but with the figures. The message is one line "FILE: density: ...".
struct OutOfMemoryError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// What the process can still get, in bytes: the least headroom under RLIMIT_AS and RLIMIT_DATA
// and MemAvailable; each empty when unlimited or unreadable.
struct AvailableMemory {
  std::optional<double> address_space, resident;
};
AvailableMemory available_memory();

// Throws OutOfMemoryError when elements times either figure of bytes_per_element exceeds what
// is available of it. `available` overrides available_memory() (for tests).
void enforce_memory_budget(const Domain& d, double elements, const BytesPerElement& bytes_per_element,
                           const AvailableMemory& available = available_memory());

// The checks of every run before it starts (the CLI's commands that mesh, the viewer on opening a
// file, a lesson and on every parameter change): enforce_element_budget, then
// enforce_memory_budget on its estimate. Returns the estimate.
ElementEstimate enforce_run_budget(const Domain& d, double max_elements, const BytesPerElement& bytes_per_element);

}  // namespace hymesh
