// Validity check and quality measures of the hybrid mesh (see hybrid_mesh.hpp). Quality follows
// the usual definitions (Verdict-style scaled Jacobian and equiangle skewness for quads; minimum
// angle and the radius ratio 2 r_in / r_circ for triangles).
#include "mesh/hybrid_mesh.hpp"
#include "geometry/predicates.hpp"
#include "stages/structured_map.hpp"
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <unordered_map>

namespace hymesh {

namespace {
std::uint64_t edge_key(int a, int b) {
  return (std::uint64_t(std::uint32_t(std::min(a, b))) << 32) | std::uint32_t(std::max(a, b));
}
double angle_deg(Vec2 u, Vec2 v) { return std::atan2(std::abs(cross(u, v)), dot2(u, v)) * 180.0 / M_PI; }
}  // namespace

std::string check_mesh(const HybridMesh& m) {
  char buf[200];
  const int n = int(m.nodes.size());
  std::unordered_map<std::uint64_t, int> uses;
  uses.reserve(2 * (m.quads.size() * 4 + m.triangles.size() * 3));
  auto element = [&](const int* v, int k, const char* kind, size_t index) -> std::string {
    for (int i = 0; i < k; ++i) {
      if (v[i] < 0 || v[i] >= n) {
        std::snprintf(buf, sizeof buf, "%s %zu refers to node %d of %d", kind, index, v[i], n);
        return buf;
      }
    }
    for (int i = 0; i < k; ++i) {
      Vec2 prev = m.nodes[size_t(v[(i + k - 1) % k])], cur = m.nodes[size_t(v[i])], next = m.nodes[size_t(v[(i + 1) % k])];
      if (orient2d(prev, cur, next) <= 0) {
        std::snprintf(buf, sizeof buf, "%s %zu is not positively oriented at its corner %d (node %d)", kind, index, i, v[i]);
        return buf;
      }
      ++uses[edge_key(v[i], v[(i + 1) % k])];
    }
    return "";
  };
  for (size_t q = 0; q < m.quads.size(); ++q)
    if (auto e = element(m.quads[q].data(), 4, "quad", q); !e.empty()) return e;
  for (size_t t = 0; t < m.triangles.size(); ++t)
    if (auto e = element(m.triangles[t].data(), 3, "triangle", t); !e.empty()) return e;
  std::unordered_map<std::uint64_t, int> boundary;
  for (const BoundaryEdge& b : m.boundary_edges) ++boundary[edge_key(b.a, b.b)];
  for (const auto& [key, count] : uses) {
    int a = int(key >> 32), b = int(key & 0xffffffffu);
    bool on_boundary = boundary.count(key) > 0;
    if (count > 2 || (count == 1 && !on_boundary) || (count == 2 && on_boundary)) {
      std::snprintf(buf, sizeof buf, "edge %d-%d is used by %d element%s%s", a, b, count, count == 1 ? "" : "s",
                    on_boundary ? " but is a boundary edge" : count == 1 ? " but is not a boundary edge" : "");
      return buf;
    }
  }
  for (const auto& [key, count] : boundary)
    if (count != 1 || !uses.count(key)) {
      std::snprintf(buf, sizeof buf, "boundary edge %d-%d is %s", int(key >> 32), int(key & 0xffffffffu),
                    count != 1 ? "listed twice" : "not an edge of any element");
      return buf;
    }
  std::vector<int> order(m.nodes.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = int(i);
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    const Vec2 &p = m.nodes[size_t(a)], &q = m.nodes[size_t(b)];
    return p.x < q.x || (p.x == q.x && (p.y < q.y || (p.y == q.y && a < b)));
  });
  for (size_t i = 1; i < order.size(); ++i)
    if (m.nodes[size_t(order[i])] == m.nodes[size_t(order[i - 1])]) {
      std::snprintf(buf, sizeof buf, "nodes %d and %d coincide", order[i - 1], order[i]);
      return buf;
    }
  return "";
}

double mesh_area(const HybridMesh& m) {
  double a = 0;
  for (const auto& q : m.quads) {
    for (int i = 0; i < 4; ++i) a += 0.5 * cross(m.nodes[size_t(q[size_t(i)])], m.nodes[size_t(q[size_t((i + 1) % 4)])]);
  }
  for (const auto& t : m.triangles) {
    for (int i = 0; i < 3; ++i) a += 0.5 * cross(m.nodes[size_t(t[size_t(i)])], m.nodes[size_t(t[size_t((i + 1) % 3)])]);
  }
  return a;
}

TriangleQuality triangle_quality(Vec2 a, Vec2 b, Vec2 c) {
  double la = dist(b, c), lb = dist(c, a), lc = dist(a, b);
  double area = 0.5 * std::abs(cross(b - a, c - a));
  double s = 0.5 * (la + lb + lc);
  double r_in = area / s, r_circ = la * lb * lc / (4 * area);
  // The smallest angle is opposite the shortest side. Unless the triangle is nearly degenerate
  // (where rounding could reorder tiny angles), only the angles opposite sides within 1e-9 of the
  // shortest are computed: the others are larger by far more than atan2's rounding, so the
  // minimum is bit for bit that of all three.
  const double shortest = std::min({la, lb, lc}), longest = std::max({la, lb, lc});
  const bool well_shaped = 2 * area > 1e-6 * longest * longest;
  const double near = shortest * (1 + 1e-9);
  double m = std::numeric_limits<double>::infinity();
  if (!well_shaped || la <= near) m = std::min(m, angle_deg(b - a, c - a));
  if (!well_shaped || lb <= near) m = std::min(m, angle_deg(a - b, c - b));
  if (!well_shaped || lc <= near) m = std::min(m, angle_deg(a - c, b - c));
  // The largest angle is opposite the longest side.
  const double largest = longest == la ? angle_deg(b - a, c - a) : longest == lb ? angle_deg(a - b, c - b) : angle_deg(a - c, b - c);
  return {m, largest, 2 * r_in / r_circ};
}

MeshStats mesh_stats(const HybridMesh& m) {
  MeshStats s;
  s.nodes = m.nodes.size(), s.quads = m.quads.size(), s.triangles = m.triangles.size();
  for (const auto& q : m.quads) {
    QuadQuality qq = quad_quality(m.nodes[size_t(q[0])], m.nodes[size_t(q[1])], m.nodes[size_t(q[2])], m.nodes[size_t(q[3])], 1);
    s.min_scaled_jacobian = std::min(s.min_scaled_jacobian, qq.scaled_jacobian);
    s.max_aspect_ratio = std::max(s.max_aspect_ratio, qq.edge_ratio);
    s.max_skewness = std::max(s.max_skewness, qq.skewness);
  }
  double rr = 0;
  for (const auto& t : m.triangles) {
    TriangleQuality tq = triangle_quality(m.nodes[size_t(t[0])], m.nodes[size_t(t[1])], m.nodes[size_t(t[2])]);
    s.min_angle_deg = std::min(s.min_angle_deg, tq.min_angle_deg);
    s.max_angle_deg = std::max(s.max_angle_deg, tq.max_angle_deg);
    ++s.min_angle_histogram[std::min<size_t>(5, size_t(std::max(0.0, tq.min_angle_deg) / 10.0))];
    rr += tq.radius_ratio;
  }
  if (!m.triangles.empty()) s.mean_radius_ratio = rr / double(m.triangles.size());
  s.problem = check_mesh(m);
  s.conforming = s.problem.empty();
  return s;
}

}  // namespace hymesh
