// Validity check, statistics and quality histograms of the hybrid mesh (see hybrid_mesh.hpp); the
// measures of one element are those of mesh/quality.hpp.
#include "mesh/hybrid_mesh.hpp"
#include "geometry/predicates.hpp"
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdio>
#include <limits>
#include <cstdint>
#include <thread>

namespace hymesh {

namespace {

// Whether two of the points are equal (x == x', y == y'; -0 equals 0), or a coordinate is NaN
// (which the caller's sort then handles as it always did). Open addressing with linear probing
// over the coordinates' bits, 4 bytes a slot, at most half the slots full.
bool any_coincident_nodes(const std::vector<Vec2>& nodes) {
  if (nodes.size() >= (std::size_t(1) << 30)) return true;
  std::size_t slots = 16;
  while (slots < 2 * nodes.size()) slots *= 2;
  std::vector<std::uint32_t> table(slots, 0);  // node index + 1; 0 empty
  auto bits = [](double v) { return std::bit_cast<std::uint64_t>(v == 0 ? 0.0 : v); };
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const Vec2 p = nodes[i];
    if (std::isnan(p.x) || std::isnan(p.y)) return true;
    std::uint64_t h = bits(p.x) * 0x9E3779B97F4A7C15ULL ^ bits(p.y) * 0xC2B2AE3D27D4EB4FULL;
    h ^= h >> 29;
    for (std::size_t s = std::size_t(h) & (slots - 1);; s = (s + 1) & (slots - 1)) {
      if (table[s] == 0) {
        table[s] = std::uint32_t(i + 1);
        break;
      }
      const Vec2 q = nodes[table[s] - 1];
      if (q.x == p.x && q.y == p.y) return true;
    }
  }
  return false;
}

}  // namespace

// The edge checks sort every element edge and boundary edge into the row of its smaller end
// node (a counting sort into compressed rows, 4 bytes an edge, where a hash map took some 60 and
// most of the time), then count the uses of each edge within its row. Problems of element edges
// are reported before those of boundary edges, each kind in order of the edge's end nodes.
std::string check_mesh(const HybridMesh& m) {
  char buf[200];
  const int n = int(m.nodes.size());
  auto element = [&](const int* v, int k, const char* kind, size_t index) -> std::string {
    for (int i = 0; i < k; ++i) {
      if (v[i] < 0 || v[i] >= n) {
        std::snprintf(buf, sizeof buf, "%s %zu refers to node %d of %d", kind, index, v[i], n);
        return buf;
      }
    }
    // A triangle's three corners are one exact orientation test (its sign is the same for every
    // rotation of the three points), so only corner 0, which would be reported first, is tried.
    for (int i = 0; i < (k == 3 ? 1 : k); ++i) {
      Vec2 prev = m.nodes[size_t(v[(i + k - 1) % k])], cur = m.nodes[size_t(v[i])], next = m.nodes[size_t(v[(i + 1) % k])];
      if (orient2d(prev, cur, next) <= 0) {
        std::snprintf(buf, sizeof buf, "%s %zu is not positively oriented at its corner %d (node %d)", kind, index, i, v[i]);
        return buf;
      }
    }
    return "";
  };
  for (size_t q = 0; q < m.quads.size(); ++q)
    if (auto e = element(m.quads[q].data(), 4, "quad", q); !e.empty()) return e;
  for (size_t t = 0; t < m.triangles.size(); ++t)
    if (auto e = element(m.triangles[t].data(), 3, "triangle", t); !e.empty()) return e;
  std::string boundary_problem;  // the first one, reported when the element edges are fine
  auto boundary_message = [&](int a, int b, bool twice) {
    if (!boundary_problem.empty()) return;
    std::snprintf(buf, sizeof buf, "boundary edge %d-%d is %s", a, b, twice ? "listed twice" : "not an edge of any element");
    boundary_problem = buf;
  };
  {
    // Row a holds 2 b + 1 for a boundary edge a-b and 2 b for an element's, a < b (b < 2^31, so
    // this fits 32 bits).
    std::vector<std::size_t> start(size_t(n) + 2, 0);
    auto each_edge = [&](auto&& f) {
      for (const auto& q : m.quads)
        for (int i = 0; i < 4; ++i) f(q[size_t(i)], q[size_t((i + 1) % 4)], 0u);
      for (const auto& t : m.triangles)
        for (int i = 0; i < 3; ++i) f(t[size_t(i)], t[size_t((i + 1) % 3)], 0u);
      for (const BoundaryEdge& e : m.boundary_edges)
        if (e.a >= 0 && e.a < n && e.b >= 0 && e.b < n) f(e.a, e.b, 1u);
    };
    for (const BoundaryEdge& e : m.boundary_edges)  // no element uses a node that does not exist
      if (!(e.a >= 0 && e.a < n && e.b >= 0 && e.b < n)) boundary_message(std::min(e.a, e.b), std::max(e.a, e.b), false);
    each_edge([&](int a, int b, unsigned) { ++start[size_t(std::min(a, b)) + 2]; });
    for (size_t i = 2; i < start.size(); ++i) start[i] += start[i - 1];
    std::vector<std::uint32_t> row(start.back());
    each_edge([&](int a, int b, unsigned boundary) {
      row[start[size_t(std::min(a, b)) + 1]++] = (std::uint32_t(std::max(a, b)) << 1) | boundary;
    });
    for (int a = 0; a < n; ++a) {  // row a is now row[start[a] .. start[a + 1])
      std::uint32_t* first = row.data() + start[size_t(a)];
      std::uint32_t* last = row.data() + start[size_t(a) + 1];
      std::sort(first, last);
      for (std::uint32_t* e = first; e != last;) {
        const int b = int(*e >> 1);
        int count = 0, listed = 0;
        for (; e != last && int(*e >> 1) == b; ++e) {
          if (*e & 1) ++listed;
          else ++count;
        }
        const bool on_boundary = listed > 0;
        if (count > 2 || (count == 1 && !on_boundary) || (count == 2 && on_boundary)) {
          std::snprintf(buf, sizeof buf, "edge %d-%d is used by %d element%s%s", a, b, count, count == 1 ? "" : "s",
                        on_boundary ? " but is a boundary edge" : count == 1 ? " but is not a boundary edge" : "");
          return buf;
        }
        if (listed > 1 || (listed == 1 && count == 0)) boundary_message(a, b, listed > 1);
      }
    }
  }
  if (!boundary_problem.empty()) return boundary_problem;
  // Coincident nodes: first a hash table of the coordinates finds in one pass whether any two
  // nodes coincide (in a valid mesh none do); only then, or when a coordinate is NaN, the sort
  // below names the pair it always named.
  if (!any_coincident_nodes(m.nodes)) return "";
  // Coincident nodes: sorted by (x, y, index), with the coordinates alongside the index so the
  // sort reads no node list.
  struct Keyed {
    double x, y;
    int index;
  };
  std::vector<Keyed> order(m.nodes.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = {m.nodes[i].x, m.nodes[i].y, int(i)};
  std::sort(order.begin(), order.end(), [](const Keyed& p, const Keyed& q) {
    return p.x < q.x || (p.x == q.x && (p.y < q.y || (p.y == q.y && p.index < q.index)));
  });
  for (size_t i = 1; i < order.size(); ++i)
    if (order[i].x == order[i - 1].x && order[i].y == order[i - 1].y) {
      std::snprintf(buf, sizeof buf, "nodes %d and %d coincide", order[i - 1].index, order[i].index);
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

MeshStats mesh_stats(const HybridMesh& m) {
  MeshStats s;
  // check_mesh reads the mesh only and writes only s.problem: on a second thread, beside the
  // quality loop, for a large mesh.
  std::thread checker;
  if (m.element_count() >= 100000) checker = std::thread([&] { s.problem = check_mesh(m); });
  s.nodes = m.nodes.size(), s.quads = m.quads.size(), s.triangles = m.triangles.size();
  for (const auto& q : m.quads) {
    QuadQuality qq = quad_quality(m.nodes[size_t(q[0])], m.nodes[size_t(q[1])], m.nodes[size_t(q[2])], m.nodes[size_t(q[3])], 1);
    s.min_scaled_jacobian = std::min(s.min_scaled_jacobian, qq.scaled_jacobian);
    s.max_aspect_ratio = std::max(s.max_aspect_ratio, qq.edge_ratio);
    s.max_skewness = std::max(s.max_skewness, qq.skewness);
  }
  double rr = 0;
  const Histogram angle_bins = make_histogram({}, 0, 60, int(s.min_angle_histogram.size()));  // 10-degree bins
  s.zone_min_angle_deg.assign(m.zone_names.size(), 180.0);
  // The figures are triangle_quality's, bit for bit, but its atan2 are taken only where they can
  // decide one (see TriangleCosines): for a triangle whose smallest angle's cosine comes within
  // the slack of the largest so far (overall or in its zone), whose largest angle's cosine comes
  // within it of the smallest so far, or whose cosine is that close to a histogram edge's. Every
  // other triangle's angle is further from the extreme than any rounding, and its bin follows
  // from the cosine. The radius ratios are summed in triangle order as before.
  constexpr double slack = kAngleCosineSlack;
  std::array<double, 8> edge_cos{};  // the cosines of the inner bin edges, 10 .. 50 degrees
  const int inner_edges = angle_bins.bins() - 1;
  for (int e = 0; e < inner_edges; ++e) edge_cos[size_t(e)] = std::cos(angle_bins.edge(e + 1) * M_PI / 180.0);
  double best_cos = -2, worst_cos = 2;  // the extreme cosines seen (smallest and largest angle)
  std::vector<double> zone_best_cos(m.zone_names.size(), -2);
  for (size_t k = 0; k < m.triangles.size(); ++k) {
    const auto& t = m.triangles[k];
    const Vec2 a = m.nodes[size_t(t[0])], b = m.nodes[size_t(t[1])], c = m.nodes[size_t(t[2])];
    const TriangleCosines tc = triangle_cosines(a, b, c);
    const size_t zone = size_t(m.triangle_zone[k]);
    double& zone_min = s.zone_min_angle_deg[zone];
    rr += tc.radius_ratio;
    if (!tc.well_shaped) {
      const TriangleQuality tq = triangle_quality(a, b, c);
      s.min_angle_deg = std::min(s.min_angle_deg, tq.min_angle_deg);
      zone_min = std::min(zone_min, tq.min_angle_deg);
      s.max_angle_deg = std::max(s.max_angle_deg, tq.max_angle_deg);
      ++s.min_angle_histogram[size_t(angle_bins.bin_of(tq.min_angle_deg))];
      continue;
    }
    const double mc = tc.min_angle_cos;
    int bin = 0;
    bool exact_bin = false;
    for (int e = 0; e < inner_edges; ++e) {
      exact_bin |= std::abs(mc - edge_cos[size_t(e)]) <= slack;
      bin += mc < edge_cos[size_t(e)];
    }
    const bool min_candidate = mc >= best_cos - slack || mc >= zone_best_cos[zone] - slack;
    const bool max_candidate = tc.max_angle_cos <= worst_cos + slack;
    if (exact_bin || min_candidate || max_candidate) {
      const TriangleQuality tq = triangle_quality(a, b, c);
      if (exact_bin) bin = angle_bins.bin_of(tq.min_angle_deg);
      if (min_candidate) {
        s.min_angle_deg = std::min(s.min_angle_deg, tq.min_angle_deg);
        zone_min = std::min(zone_min, tq.min_angle_deg);
        best_cos = std::max(best_cos, mc);
        zone_best_cos[zone] = std::max(zone_best_cos[zone], mc);
      }
      if (max_candidate) {
        s.max_angle_deg = std::max(s.max_angle_deg, tq.max_angle_deg);
        worst_cos = std::min(worst_cos, tc.max_angle_cos);
      }
    }
    ++s.min_angle_histogram[size_t(bin)];
  }
  if (!m.triangles.empty()) s.mean_radius_ratio = rr / double(m.triangles.size());
  if (checker.joinable()) checker.join();
  else s.problem = check_mesh(m);
  s.conforming = s.problem.empty();
  return s;
}

double Histogram::edge(int k) const {
  const int n = bins();
  if (k <= 0 || n == 0) return lo;
  if (k >= n) return hi;
  return lo + (hi - lo) * double(k) / double(n);
}

int Histogram::bin_of(double v) const {
  const int n = bins();
  if (n <= 1 || !(v >= lo)) return 0;  // NaN too: it goes with the worst, the first bin
  if (v >= hi) return n - 1;
  // The estimate can be one off next to an edge; the edges themselves decide.
  int k = std::clamp(int(std::floor((v - lo) / (hi - lo) * double(n))), 0, n - 1);
  while (k + 1 < n && v >= edge(k + 1)) ++k;
  while (k > 0 && v < edge(k)) --k;
  return k;
}

Histogram make_histogram(const std::vector<double>& values, double lo, double hi, int bins) {
  Histogram h;
  h.lo = lo, h.hi = hi;
  h.counts.assign(size_t(std::max(1, bins)), 0);
  double sum = 0;
  for (double v : values) {
    if (h.total == 0) h.min = h.max = v;
    h.min = std::min(h.min, v);
    h.max = std::max(h.max, v);
    sum += v;
    ++h.total;
    ++h.counts[size_t(h.bin_of(v))];
  }
  if (h.total) h.mean = sum / double(h.total);
  return h;
}

const std::vector<QualityMeasureInfo>& quality_measures() {
  constexpr double none = std::numeric_limits<double>::quiet_NaN();
  static const std::vector<QualityMeasureInfo> list = {
      // 5-degree bars over [0, 60], as the viewer's panel; the thresholds (20 and 30 degrees) are bar edges.
      {QualityMeasure::MinAngle, "min-angle", "Triangle minimum angle", "smallest angle of each triangle",
       "triangles", true, 0, 60, 12, kFairMinAngleDeg, kGoodMinAngleDeg},
      // The largest angle of a triangle is at least 60 degrees; 10-degree bars up to 180.
      {QualityMeasure::MaxAngle, "max-angle", "Triangle maximum angle", "largest angle of each triangle",
       "triangles", true, 60, 180, 12, none, none},
      // 2 r_in / r_circ, 1 for an equilateral triangle.
      {QualityMeasure::RadiusRatio, "radius-ratio", "Triangle radius ratio",
       "radius ratio 2 r_in / r_circ of each triangle", "triangles", false, 0, 1, 20, none, none},
      // 0.1 bars over [0, 1], as the viewer's panel; the thresholds (0.4 and 0.7) are bar edges.
      {QualityMeasure::Jacobian, "jacobian", "Quadrilateral scaled Jacobian", "scaled Jacobian of each quad",
       "quads", false, 0, 1, 10, kFairScaledJacobian, kGoodScaledJacobian},
  };
  return list;
}

const QualityMeasureInfo* find_quality_measure(const std::string& name) {
  for (const QualityMeasureInfo& q : quality_measures())
    if (name == q.name) return &q;
  return nullptr;
}

std::string quality_measure_names() {
  std::string out;
  const auto& list = quality_measures();
  for (size_t i = 0; i < list.size(); ++i) {
    if (i) out += i + 1 == list.size() ? " or " : ", ";
    out += list[i].name;
  }
  return out;
}

std::vector<double> quality_values(const HybridMesh& m, QualityMeasure q) {
  std::vector<double> out;
  const auto& n = m.nodes;
  if (q == QualityMeasure::Jacobian) {
    out.reserve(m.quads.size());
    for (const auto& e : m.quads)
      out.push_back(quad_quality(n[size_t(e[0])], n[size_t(e[1])], n[size_t(e[2])], n[size_t(e[3])], 1).scaled_jacobian);
    return out;
  }
  out.reserve(m.triangles.size());
  for (const auto& t : m.triangles) {
    const TriangleQuality tq = triangle_quality(n[size_t(t[0])], n[size_t(t[1])], n[size_t(t[2])]);
    out.push_back(q == QualityMeasure::MinAngle ? tq.min_angle_deg
                  : q == QualityMeasure::MaxAngle ? tq.max_angle_deg
                                                  : tq.radius_ratio);
  }
  return out;
}

}  // namespace hymesh
