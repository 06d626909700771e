// Accessors and validation of the Delaunay kernel: the compacted triangle list, the topology
// check (neighbours, ghosts, orientation, flags) and the exact local Delaunay test used by the
// tests and the --check-steps command.
#include "mesh/delaunay.hpp"

#include <algorithm>
#include <sstream>
#include <utility>

#include "geometry/predicates.hpp"
#include "mesh/delaunay_detail.hpp"

namespace hymesh {

using namespace delaunay_detail;

std::vector<Tri> Triangulation::triangles() const {
  std::vector<int> new_id(tris_.size(), -1);
  int count = 0;
  for (size_t t = 0; t < tris_.size(); ++t)
    if (!tris_[t].is_ghost()) new_id[t] = count++;
  std::vector<Tri> out;
  out.reserve(static_cast<size_t>(count));
  for (const Tri& tri : tris_) {
    if (tri.is_ghost()) continue;
    Tri copy = tri;
    for (int k = 0; k < 3; ++k) copy.nb[k] = copy.nb[k] >= 0 ? new_id[static_cast<size_t>(copy.nb[k])] : -1;
    out.push_back(copy);
  }
  return out;
}

std::string Triangulation::check_topology() const {
  std::ostringstream err;
  const int n_tris = static_cast<int>(tris_.size());
  const int n_points = static_cast<int>(points_.size());
  std::vector<std::pair<int, int>> directed;
  directed.reserve(3 * tris_.size());
  int finite = 0;
  for (int t = 0; t < n_tris; ++t) {
    const Tri& tri = tris_[t];
    for (int k = 0; k < 3; ++k) {
      const int v = tri.v[k];
      if (v == kGhostVertex ? k != 2 : (v < 0 || v >= n_points || point_state_[static_cast<size_t>(v)] != kVertex)) {
        err << "triangle " << t << ": bad vertex " << v << " at " << k;
        return err.str();
      }
    }
    if (tri.v[0] == tri.v[1] || tri.v[1] == tri.v[2] || tri.v[0] == tri.v[2]) {
      err << "triangle " << t << ": repeated vertex";
      return err.str();
    }
    if (!tri.is_ghost()) {
      ++finite;
      if (orient2d(points_[static_cast<size_t>(tri.v[0])], points_[static_cast<size_t>(tri.v[1])], points_[static_cast<size_t>(tri.v[2])]) <= 0) {
        err << "triangle " << t << " (" << tri.v[0] << "," << tri.v[1] << "," << tri.v[2] << ") is not counter-clockwise";
        return err.str();
      }
    }
    for (int k = 0; k < 3; ++k) {
      const int u = tri.v[next3(k)], w = tri.v[prev3(k)];
      directed.emplace_back(u, w);
      const int n = tri.nb[k];
      if (n < 0) {
        if (!outside_removed_) {
          err << "triangle " << t << ": missing neighbour " << k << " before remove_outside";
          return err.str();
        }
        continue;
      }
      if (n >= n_tris) {
        err << "triangle " << t << ": neighbour index " << n << " out of range";
        return err.str();
      }
      const Tri& other = tris_[n];
      const int j = slot_pointing_to(other, t);
      if (j < 0 || other.v[next3(j)] != w || other.v[prev3(j)] != u) {
        err << "triangles " << t << " and " << n << ": neighbour links not symmetric";
        return err.str();
      }
      if ((other.edge[j] & kEdgeConstrained) != (tri.edge[k] & kEdgeConstrained)) {
        err << "triangles " << t << " and " << n << ": constrained flag differs";
        return err.str();
      }
    }
  }
  if (finite != finite_count_) {
    err << "finite triangle count " << finite << " != recorded " << finite_count_;
    return err.str();
  }
  // Each directed edge once: an undirected edge then has at most two triangles.
  std::sort(directed.begin(), directed.end());
  if (std::adjacent_find(directed.begin(), directed.end()) != directed.end()) {
    err << "a directed edge is used by two triangles";
    return err.str();
  }
  int vertices = 0;
  for (int v = 0; v < n_points; ++v) {
    if (point_state_[static_cast<size_t>(v)] != kVertex) continue;
    const int t = vertex_tri_[static_cast<size_t>(v)];
    if (t < 0 || t >= n_tris || slot_of(tris_[t], v) < 0) {
      if (outside_removed_ && t < 0) continue;  // a vertex left outside the domain
      err << "vertex " << v << ": incident triangle link is wrong";
      return err.str();
    }
    ++vertices;
  }
  // Euler characteristic. Before remove_outside the ghosts close the plane into a sphere:
  // V + 1 - E + F = 2. Afterwards V' - E + F = 2C - B, with C the edge-connected components,
  // B the boundary cycles, and V' counting a boundary vertex once per boundary edge leaving it
  // (so pinched vertices are counted per fan).
  long long edges_twice = 0, boundary_edges = 0;
  for (const Tri& tri : tris_)
    for (int k = 0; k < 3; ++k) {
      edges_twice += tri.nb[k] >= 0 ? 1 : 2;
      if (tri.nb[k] < 0) ++boundary_edges;
    }
  const long long edges = edges_twice / 2;
  if (tris_.empty()) return "";
  if (!outside_removed_) {
    const long long chi = vertices + 1 - edges + n_tris;
    if (chi != 2) {
      err << "Euler characteristic " << chi << " != 2";
      return err.str();
    }
    return "";
  }
  std::vector<int> component(tris_.size(), -1);
  int components = 0;
  for (int s = 0; s < n_tris; ++s) {
    if (component[s] >= 0) continue;
    std::vector<int> stack{s};
    component[s] = components;
    while (!stack.empty()) {
      const int t = stack.back();
      stack.pop_back();
      for (int n : tris_[t].nb)
        if (n >= 0 && component[n] < 0) {
          component[n] = components;
          stack.push_back(n);
        }
    }
    ++components;
  }
  std::vector<uint8_t> on_boundary(points_.size(), 0);
  std::vector<uint8_t> seen(3 * tris_.size(), 0);  // boundary edge slot 3t + k visited
  int cycles = 0;
  for (int t0 = 0; t0 < n_tris; ++t0) {
    for (int k0 = 0; k0 < 3; ++k0) {
      if (tris_[t0].nb[k0] >= 0 || seen[static_cast<size_t>(3 * t0 + k0)]) continue;
      ++cycles;
      int t = t0, k = k0;
      while (!seen[static_cast<size_t>(3 * t + k)]) {
        seen[static_cast<size_t>(3 * t + k)] = 1;
        const int b = tris_[t].v[prev3(k)];
        on_boundary[static_cast<size_t>(b)] = 1;
        // Next boundary edge leaving b: turn around b through the triangles on the left.
        int s = t, i = slot_of(tris_[s], b);
        while (tris_[s].nb[prev3(i)] >= 0) {
          s = tris_[s].nb[prev3(i)];
          i = slot_of(tris_[s], b);
        }
        t = s;
        k = prev3(i);
      }
    }
  }
  long long fans = 0;
  for (int v = 0; v < n_points; ++v)
    if (point_state_[static_cast<size_t>(v)] == kVertex && vertex_tri_[static_cast<size_t>(v)] >= 0 && !on_boundary[static_cast<size_t>(v)]) ++fans;
  fans += boundary_edges;
  const long long chi = fans - edges + n_tris;
  if (chi != 2LL * components - cycles) {
    err << "Euler characteristic " << chi << " != 2C - B = " << 2LL * components - cycles;
    return err.str();
  }
  return "";
}

bool Triangulation::is_locally_delaunay(bool ignore_constrained) const {
  for (int t = 0; t < static_cast<int>(tris_.size()); ++t) {
    const Tri& tri = tris_[t];
    if (tri.is_ghost()) {
      // Hull convexity at v[1]: the next ghost (v[1], c, G) must not turn the hull inwards.
      const int n = tri.nb[0];
      if (n >= 0 && orient2d(points_[static_cast<size_t>(tri.v[0])], points_[static_cast<size_t>(tri.v[1])],
                             points_[static_cast<size_t>(tris_[n].v[1])]) > 0)
        return false;
      continue;
    }
    for (int k = 0; k < 3; ++k) {
      const int n = tri.nb[k];
      if (n < 0 || n < t || tris_[n].is_ghost()) continue;
      if (ignore_constrained && (tri.edge[k] & kEdgeConstrained)) continue;
      const int q = tris_[n].v[slot_pointing_to(tris_[n], t)];
      if (incircle(points_[static_cast<size_t>(tri.v[0])], points_[static_cast<size_t>(tri.v[1])],
                   points_[static_cast<size_t>(tri.v[2])], points_[static_cast<size_t>(q)]) > 0)
        return false;
    }
  }
  return true;
}

}  // namespace hymesh
