// Stage 2 (paper §3.1): structured quadrilateral rings between two loops by the map
// H(u,v) = r'(u)(1-v) + s'(u)v (the mathematics: structured/ring_map.hpp, structured/layers.hpp).
// Steps, per zone: a set-up step (r' through the inner loop's sampled points, s' through the
// outer loop's, u = 0 matched, layer parameters chosen; the first zone's is the stage's set-up),
// then one step per grid node P_ij (row by row, j = 0 .. k), then one check step: every quad's
// corner Jacobians positive (a folded zone stops the pipeline with an error naming its cells), the
// outer row crossing no other loop and no other ring, and the zone's quality. The density is
// controlled on the inner loop only: the outer row is s'(u_i) at the inner loop's parameters
// u_i = t_i / m.
#pragma once
#include "stages/stage.hpp"
#include "mesh/quality.hpp"
#include "structured/normal_columns.hpp"
#include "structured/ring_map.hpp"
#include "structured/ring_thickness.hpp"

namespace hymesh {

// One structured ring (paper §3.1) as it is being built: the map, the layer parameters per
// column, and the grid whose nodes are filled one step at a time.
struct RingZone {
  int zone = -1;                  // index into Domain::zones
  RingMap map;
  Correspondence correspondence;  // how the outer loop was matched to the inner one
  std::vector<std::vector<double>> v;  // v[i][j]: layer parameters of column i
  StructuredGrid grid;            // nodes (i, j) at j * ni + i; valid for the first `mapped`
  std::size_t mapped = 0;         // nodes mapped so far (row by row)
  bool checked = false;           // fold and overlap checks done
  bool outer_is_domain_boundary = false;  // pure structured mode: the outer row is the outer loop
  std::vector<FoldedCell> folded;
  GridQuality quality;
  // Columns normal to the wall ("columns": "normal"); empty for the paper's map. With normal
  // columns `map`, `correspondence` and `v` stay empty.
  NormalColumns normal;
  bool normal_columns() const { return !normal.base.empty(); }
  RingThicknessLimit thickness;   // offset rings: where other loops made the ring thinner

  void fingerprint(StateHasher& h) const {
    h.put(zone), h.put(map.inner()), h.put(map.outer()), h.put(map.inner_params()), h.put(map.outer_params());
    h.put(map.inner_length()), h.put(map.outer_length()), h.put(int(map.reading()));
    h.put(correspondence.outer), h.put(correspondence.start_index), h.put(int(correspondence.reversed));
    h.put(correspondence.start_distance), h.put(v), h.put(grid.ni), h.put(grid.nk), h.put(grid.nodes);
    h.put(grid.inner_orientation), h.put(mapped), h.put(int(checked) + 2 * int(outer_is_domain_boundary));
    h.put(folded.size());
    for (const FoldedCell& f : folded) h.put(f.i), h.put(f.j), h.put(f.worst_corner);
    h.put(quality.scaled_jacobian.min), h.put(quality.scaled_jacobian.max);
    h.put(grid.column_point), h.put(grid.shared_rows), h.put(normal.base), h.put(normal.point), h.put(normal.direction), h.put(normal.scale);
    h.put(normal.heights), h.put(normal.shared), h.put(normal.fan_corners), h.put(normal.orientation);
    for (bool c : normal.capped) h.put(int(c));
    h.put(int(thickness.limited)), h.put(thickness.point), h.put(thickness.at), h.put(thickness.thickness);
    h.put(thickness.by), h.put(thickness.count);
  }
  std::size_t bytes() const {
    return 2 * heap_bytes(map.inner()) + 2 * heap_bytes(map.outer()) + heap_bytes(correspondence.outer) + heap_bytes(v) +
           heap_bytes(grid.nodes) + heap_bytes(folded) + heap_bytes(grid.column_point) + heap_bytes(grid.shared_rows) + heap_bytes(normal.base) +
           heap_bytes(normal.point) + heap_bytes(normal.direction) + heap_bytes(normal.scale) + heap_bytes(normal.heights) +
           heap_bytes(normal.fan_corners) + heap_bytes(normal.shared) + normal.capped.size() / 8;
  }
};
static_assert(sizeof(void*) != 8 || sizeof(RingZone) == 808, "RingZone changed: hash the new field in fingerprint(), count it in bytes()");

// The structured stage's state: the rings (one per Domain::zones entry, once started) and the
// zone being built.
struct StructuredState {
  StageCursor cursor;
  std::vector<RingZone> rings;
  std::size_t zone = 0;

  void fingerprint(StateHasher& h) const { h.put(cursor), h.put(rings), h.put(zone); }
  std::size_t bytes() const {
    std::size_t b = 0;
    for (const RingZone& r : rings) b += sizeof(RingZone) + r.bytes();
    return b;
  }
};
static_assert(sizeof(void*) != 8 || sizeof(StructuredState) == 40, "StructuredState changed: hash the new field in fingerprint(), count it in bytes()");

class StructuredZonesStage final : public StageWithState<StructuredState> {
 public:
  std::string_view name() const override { return "structured"; }
  std::string_view title() const override { return "Structured zones H(u,v)"; }
  bool applies(const PipelineState& state) const override { return !state.domain->zones.empty(); }
  double progress(const PipelineState& state) const override;
  void draw(const PipelineState& state, SceneBuilder& out) const override;

 protected:
  // The stage's set-up is the first zone's; every later zone starts with a set-up step too.
  void set_up(PipelineState& state) const override { set_up_zone(state); }
  void advance(PipelineState& state) const override;
  std::string describe(const PipelineState& state) const override;

 private:
  void set_up_zone(PipelineState& state) const;
  void map_node(PipelineState& state) const;
  void check_zone(PipelineState& state) const;
};

// The set-up of a ring with normal columns round the sampled inner loop: the columns and an
// empty grid of their size. max_thickness (one value per inner point, or null) caps each
// column's thickness (normal_columns.hpp). Throws std::invalid_argument for a bad spec.
RingZone set_up_normal_ring(int zone, const ZoneSpec& z, const std::vector<Vec2>& inner,
                            const std::vector<double>* max_thickness = nullptr);

// Draws every ring as far as it is built: finished quads, mapped nodes, folded cells highlighted.
void draw_rings(const PipelineState& state, SceneBuilder& out);
// "thickness limited to 0.0004 near (x, y) by loop 'flap' (12 of 300 points thinner than 0.005)"
// for an offset ring that other loops made thinner (RingZone::thickness), else "".
std::string ring_thickness_note(const Domain& d, const RingZone& ring);

}  // namespace hymesh
