// Benchmark of the Delaunay kernel of paper §3.2: Bowyer–Watson insertion in batch mode, BRIO
// order, for 1M uniform random points and for the 1M points of a 1000 x 1000 lattice (the worst
// case for the exact predicates: nearly every incircle test is degenerate). Prints points/second.
// When CGAL's headers are there (Debian libcgal-dev), CGAL 5.5's Delaunay_triangulation_2 with the
// Exact_predicates_inexact_constructions kernel inserts the same points (its own spatial sort,
// range insertion) side by side, and the ratio is printed.
// Usage: delaunay_bench [point count, default 1000000] [check]  (check: also validate the result)
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>
#include <vector>

#include "mesh/delaunay.hpp"
#include "mesh/hilbert.hpp"

#if __has_include(<CGAL/Delaunay_triangulation_2.h>)
#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#define HYMESH_BENCH_HAS_CGAL 1
#endif

using namespace hymesh;

namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

#ifdef HYMESH_BENCH_HAS_CGAL
// CPU seconds CGAL takes to triangulate the points (range insertion: spatial sort, then insertion).
double run_cgal(const char* name, const std::vector<Vec2>& pts) {
  using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
  std::vector<Kernel::Point_2> cgal_points;
  cgal_points.reserve(pts.size());
  for (Vec2 p : pts) cgal_points.emplace_back(p.x, p.y);
  const std::clock_t cpu0 = std::clock();
  const auto t0 = std::chrono::steady_clock::now();
  CGAL::Delaunay_triangulation_2<Kernel> dt(cgal_points.begin(), cgal_points.end());
  const double secs = seconds_since(t0);
  const double cpu = static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC;
  std::printf("%-20s n=%zu  CGAL Delaunay_triangulation_2 %.3f s wall (%.3f s cpu)  %.0f points/s wall, "
              "%.0f points/s cpu  triangles %zu\n",
              name, pts.size(), secs, cpu, static_cast<double>(pts.size()) / secs, static_cast<double>(pts.size()) / cpu,
              static_cast<size_t>(dt.number_of_faces()));
  return cpu;
}
#endif

// CPU seconds hymesh takes (ordering and insertion).
double run(const char* name, const std::vector<Vec2>& pts, bool check) {
  const std::clock_t cpu0 = std::clock();
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<int> order = brio_order(pts, 1);
  const double t_order = seconds_since(t0);
  Triangulation dt(pts);
  const auto t1 = std::chrono::steady_clock::now();
  dt.insert_all(order);
  const double t_insert = seconds_since(t1);
  const double total = t_order + t_insert;
  const double cpu = static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC;
  std::printf("%-20s n=%zu  order %.3f s  insert %.3f s  total %.3f s wall (%.3f s cpu)  "
              "%.0f points/s wall, %.0f points/s cpu  triangles %d\n",
              name, pts.size(), t_order, t_insert, total, cpu, static_cast<double>(pts.size()) / total,
              static_cast<double>(pts.size()) / cpu, dt.triangle_count());
  if (check) {
    const std::string topology = dt.check_topology();
    std::printf("  topology: %s  locally Delaunay: %s\n", topology.empty() ? "ok" : topology.c_str(),
                dt.is_locally_delaunay() ? "yes" : "NO");
  }
  return cpu;
}

void compare(const char* name, const std::vector<Vec2>& pts, bool check) {
  const double ours = run(name, pts, check);
#ifdef HYMESH_BENCH_HAS_CGAL
  const double cgal = run_cgal(name, pts);
  std::printf("%-20s hymesh / CGAL CPU time ratio %.2f\n", name, ours / cgal);
#else
  (void)ours;
  std::printf("%-20s (CGAL headers not found: no side-by-side figure)\n", name);
#endif
}

}  // namespace

int main(int argc, char** argv) {
  const size_t n = argc > 1 ? std::strtoul(argv[1], nullptr, 10) : 1000000;
  const bool check = argc > 2 && std::string(argv[2]) == "check";
  std::vector<Vec2> uniform;
  uniform.reserve(n);
  uint64_t s = 12345;
  auto next = [&s] {
    uint64_t z = (s += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return static_cast<double>((z ^ (z >> 31)) >> 11) * 0x1.0p-53;
  };
  for (size_t i = 0; i < n; ++i) {
    const double x = next();
    uniform.push_back({x, next()});
  }
  compare("uniform random", uniform, check);

  const auto side = static_cast<size_t>(std::llround(std::sqrt(static_cast<double>(n))));
  std::vector<Vec2> lattice;
  lattice.reserve(side * side);
  for (size_t i = 0; i < side; ++i)
    for (size_t j = 0; j < side; ++j) lattice.push_back({static_cast<double>(i), static_cast<double>(j)});
  compare((std::to_string(side) + "x" + std::to_string(side) + " lattice").c_str(), lattice, check);
  return 0;
}
