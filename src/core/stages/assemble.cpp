// See assemble.hpp.
#include "stages/assemble.hpp"
#include "stages/sample_boundary.hpp"
#include "stages/structured_zones.hpp"
#include "stages/unstructured.hpp"

#include <algorithm>

namespace hymesh {

namespace {

// Each edge's boundary group: the names of Loop::boundary_of_curve, numbered in loop and curve
// order (the same name on several curves or loops is one group), then the rings' own outer rows
// ("airfoil-ring"), which are boundaries only when there is no unstructured zone.
void name_boundaries(const Domain& d, HybridMesh& m) {
  auto group = [&](const std::string& name) {
    const auto at = std::find(m.boundary_names.begin(), m.boundary_names.end(), name);
    if (at != m.boundary_names.end()) return int(at - m.boundary_names.begin());
    m.boundary_names.push_back(name);
    return int(m.boundary_names.size()) - 1;
  };
  std::vector<std::vector<int>> of_curve(d.loops.size());
  for (size_t l = 0; l < d.loops.size(); ++l)
    for (size_t c = 0; c < d.loops[l].curves.size(); ++c) of_curve[l].push_back(group(d.loops[l].boundary_of_curve(c)));
  std::vector<int> of_ring_row;
  for (size_t l = d.loops.size(); l < m.loop_names.size(); ++l) of_ring_row.push_back(group(m.loop_names[l]));
  for (BoundaryEdge& e : m.boundary_edges)
    e.boundary = e.loop < int(d.loops.size()) ? of_curve[size_t(e.loop)][size_t(e.curve)]
                                              : of_ring_row[size_t(e.loop) - d.loops.size()];
  // Groups without edges (a loop inside a ring's far side, say) are kept: numbering stays stable.
}

// The mesh node number (from 0 within the ring) of each grid node: the grid's own numbering,
// except that a node a fan's column shares with its left neighbour (normal columns: the corner
// point, the rows a column born further out shares) is one node, numbered where it first appears.
std::vector<int> ring_node_numbers(const StructuredGrid& g) {
  std::vector<int> local(g.nodes.size());
  int next = 0;
  for (int j = 0; j <= g.nk; ++j)
    for (int i = 0; i < g.ni; ++i) {
      const size_t n = size_t(g.index(i, j));
      local[n] = i > 0 && g.shares(i, j) ? local[size_t(g.index(i - 1, j))] : next++;
    }
  return local;
}

}  // namespace

HybridMesh assemble_mesh(const PipelineState& state) {
  const Domain& d = *state.domain;
  static const std::vector<RingZone> no_rings;
  const StructuredState* structured = state.find<StructuredState>();
  const std::vector<RingZone>& rings = structured ? structured->rings : no_rings;
  const std::vector<LoopSamples>& loop_samples = state.get<SampleState>().loops;
  HybridMesh m;
  for (const Loop& l : d.loops) m.loop_names.push_back(l.name);
  for (const RingZone& ring : rings) {
    const StructuredGrid& g = ring.grid;
    const ZoneSpec& z = d.zones[size_t(ring.zone)];
    const int zone_index = int(m.zone_names.size());
    m.zone_names.push_back("ring" + std::to_string(ring.zone));
    const int base = int(m.nodes.size());
    const std::vector<int> local = ring_node_numbers(g);
    for (size_t n = 0; n < g.nodes.size(); ++n)
      if (local[n] == int(m.nodes.size()) - base) m.nodes.push_back(g.nodes[n]);
    auto id = [&](int i, int j) { return base + local[size_t(g.index(i, j))]; };
    const bool flip = g.inner_orientation > 0;  // cells (i,j),(i+1,j),(i+1,j+1),(i,j+1) are CCW round a CW hole
    for (int j = 0; j < g.nk; ++j)
      for (int i = 0; i < g.cells_per_row(); ++i) {
        std::array<int, 4> q = {id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)};
        if (flip) q = {q[0], q[3], q[2], q[1]};
        const StructuredGrid::CellKind kind = g.cell_kind(i, j);
        if (kind == StructuredGrid::CellKind::Empty) continue;
        if (kind == StructuredGrid::CellKind::Triangle) {  // a fan's cell: the triangle without the repeated corner
          m.triangles.push_back(flip ? std::array<int, 3>{q[0], q[1], q[2]} : std::array<int, 3>{q[0], q[2], q[3]});
          m.triangle_zone.push_back(zone_index);
          continue;
        }
        if (kind == StructuredGrid::CellKind::Pair) {  // (i,j),(i+1,j),(i,j+1) and (i+1,j),(i+1,j+1),(i,j+1)
          const std::array<int, 4> c = {id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)};
          for (std::array<int, 3> t : {std::array<int, 3>{c[0], c[1], c[3]}, std::array<int, 3>{c[1], c[2], c[3]}}) {
            if (flip) std::swap(t[1], t[2]);
            m.triangles.push_back(t);
            m.triangle_zone.push_back(zone_index);
          }
          continue;
        }
        m.quads.push_back(q);
        m.quad_zone.push_back(zone_index);
      }
    const LoopSamples& inner = loop_samples[size_t(z.inner_loop)];
    int outer_tag;
    if (ring.outer_is_domain_boundary) {
      outer_tag = z.outer_loop;
    } else {
      outer_tag = int(m.loop_names.size());
      m.loop_names.push_back(d.loops[size_t(z.inner_loop)].name + "-ring");
    }
    for (int i = 0; i < g.cells_per_row(); ++i) {
      const int point = g.column_point.empty() ? i : g.column_point[size_t(i)];
      BoundaryEdge in{id(i, 0), id(i + 1, 0), z.inner_loop, inner.edge_curve[size_t(point)], -1};
      BoundaryEdge out{id(i + 1, g.nk), id(i, g.nk), outer_tag, 0, -1};
      if (flip) std::swap(in.a, in.b), std::swap(out.a, out.b);
      if (!g.shares(i + 1, 0)) m.boundary_edges.push_back(in);
      m.boundary_edges.push_back(out);
    }
  }
  // The unstructured zone: its ring points are the rings' nodes (shared), the rest new nodes.
  const ZoneBoundary* zone = zone_boundary(state);
  const ZoneMesh* mesh = zone_mesh(state);
  if (zone && zone->exists && mesh) {
    const ZoneBoundary& u = *zone;
    std::vector<int> ring_base(rings.size(), 0);
    std::vector<std::vector<int>> ring_local(rings.size());
    for (size_t r = 0, base = 0; r < rings.size(); ++r) {
      ring_base[r] = int(base);
      ring_local[r] = ring_node_numbers(rings[r].grid);
      base += size_t(*std::max_element(ring_local[r].begin(), ring_local[r].end())) + 1;
    }
    std::vector<int> node_of(mesh->points.size());
    m.nodes.reserve(m.nodes.size() + mesh->points.size());  // at most: the ring points are not new
    for (size_t k = 0; k < mesh->points.size(); ++k) {
      if (k < u.boundary_points && u.ring_node[k].first >= 0) {
        node_of[k] = ring_base[size_t(u.ring_node[k].first)] + ring_local[size_t(u.ring_node[k].first)][size_t(u.ring_node[k].second)];
      } else {
        node_of[k] = int(m.nodes.size());
        m.nodes.push_back(mesh->points[k]);
      }
    }
    const int zone_index = int(m.zone_names.size());
    m.zone_names.push_back("unstructured");
    m.triangles.reserve(mesh->triangles.size());
    m.triangle_zone.reserve(mesh->triangles.size());
    for (const auto& t : mesh->triangles) {
      m.triangles.push_back({node_of[size_t(t[0])], node_of[size_t(t[1])], node_of[size_t(t[2])]});
      m.triangle_zone.push_back(zone_index);
    }
    // The rings' outer rows are interfaces now, not boundaries; the zone's other loops are.
    std::vector<BoundaryEdge> kept;
    for (const BoundaryEdge& e : m.boundary_edges)
      if (e.loop < int(d.loops.size())) kept.push_back(e);
    m.boundary_edges = std::move(kept);
    m.loop_names.resize(d.loops.size());
    size_t base = 0;
    for (size_t l = 0; l < u.zone.loops.size(); ++l) {
      const size_t n = u.zone.loops[l].size();
      if (u.loop_tag[l] >= 0) {
        const LoopSamples& samples = loop_samples[size_t(u.loop_tag[l])];
        for (size_t k = 0; k < n; ++k)
          m.boundary_edges.push_back({node_of[base + k], node_of[base + (k + 1) % n], u.loop_tag[l], samples.edge_curve[k], -1});
      }
      base += n;
    }
  }
  name_boundaries(d, m);
  return m;
}

}  // namespace hymesh
