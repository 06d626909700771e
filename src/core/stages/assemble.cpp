// See assemble.hpp.
#include "stages/assemble.hpp"

namespace hymesh {

HybridMesh assemble_mesh(const PipelineState& state) {
  const Domain& d = *state.domain;
  HybridMesh m;
  for (const Loop& l : d.loops) m.loop_names.push_back(l.name);
  for (const RingZone& ring : state.rings) {
    const StructuredGrid& g = ring.grid;
    const ZoneSpec& z = d.zones[size_t(ring.zone)];
    const int zone_index = int(m.zone_names.size());
    m.zone_names.push_back("ring" + std::to_string(ring.zone));
    const int base = int(m.nodes.size());
    m.nodes.insert(m.nodes.end(), g.nodes.begin(), g.nodes.end());
    auto id = [&](int i, int j) { return base + g.index(i, j); };
    const bool flip = g.inner_orientation > 0;  // cells (i,j),(i+1,j),(i+1,j+1),(i,j+1) are CCW round a CW hole
    for (int j = 0; j < g.nk; ++j)
      for (int i = 0; i < g.cells_per_row(); ++i) {
        std::array<int, 4> q = {id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)};
        if (flip) q = {q[0], q[3], q[2], q[1]};
        m.quads.push_back(q);
        m.quad_zone.push_back(zone_index);
      }
    const LoopSamples& inner = state.samples[size_t(z.inner_loop)];
    int outer_tag;
    if (ring.outer_is_domain_boundary) {
      outer_tag = z.outer_loop;
    } else {
      outer_tag = int(m.loop_names.size());
      m.loop_names.push_back(d.loops[size_t(z.inner_loop)].name + "-ring");
    }
    for (int i = 0; i < g.cells_per_row(); ++i) {
      BoundaryEdge in{id(i, 0), id(i + 1, 0), z.inner_loop, inner.edge_curve[size_t(i)]};
      BoundaryEdge out{id(i + 1, g.nk), id(i, g.nk), outer_tag, 0};
      if (flip) std::swap(in.a, in.b), std::swap(out.a, out.b);
      m.boundary_edges.push_back(in);
      m.boundary_edges.push_back(out);
    }
  }
  return m;
}

}  // namespace hymesh
