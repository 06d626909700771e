// Structured zones stage (see structured_zones.hpp; paper §3.1, eqs. 1-17 as corrected in
// docs/paper-notes.md: u_i = t_i / m, not t_i / N1).
#include "stages/structured_zones.hpp"
#include "geometry/polygon.hpp"
#include "geometry/predicates.hpp"
#include "structured/layers.hpp"
#include "structured/ring_thickness.hpp"
#include <algorithm>
#include <cmath>
#include <numbers>
#include "stages/sample_boundary.hpp"
#include <stdexcept>

namespace hymesh {

std::string ring_thickness_note(const Domain& d, const RingZone& ring) {
  const RingThicknessLimit& t = ring.thickness;
  if (!t.limited) return {};
  const std::string by = t.by >= 0 ? " by loop '" + d.loops[size_t(t.by)].name + "'" : "";
  return narrate("thickness limited to {:.3g} near ({:.6g}, {:.6g}){} ({} of {} points thinner than {:.6g})",
                 t.thickness, t.at.x, t.at.y, by, t.count, ring.grid.ni, d.zones[size_t(ring.zone)].offset_distance);
}

std::string StructuredZonesStage::describe(const PipelineState& state) const {
  const Domain& d = *state.domain;
  const StructuredState& st = own(state);
  if (const auto* e = find_event<event::RingSetUp>(state.events)) {
    const RingZone& ring = st.rings[size_t(e->zone)];
    const ZoneSpec& z = d.zones[size_t(e->zone)];
    if (ring.normal_columns()) {
      const NormalColumns& c = ring.normal;
      return narrate("zone {} set up with normal columns (the wall-normal correspondence, not the paper's chord-length "
                     "H(u,v)): {} columns from the {} points of '{}' along their smoothed normals, {} fan{} of collapsed "
                     "columns at sharp convex corners, their sectors halved layer by layer; {} {} layers, first height {:.6g}, "
                     "thickness {:.6g}{}",
                     e->zone, c.columns(), c.point.back() + 1, d.loops[size_t(z.inner_loop)].name,
                     c.fan_corners.size(), c.fan_corners.size() == 1 ? "" : "s", z.layers, z.distribution,
                     c.heights.front()[1], z.offset_distance, ring.thickness.limited ? "; " + ring_thickness_note(d, ring) : "");
    }
    return narrate("zone {} set up: r'(u) through the {} points of '{}' (m = {:.6g}), s'(u) {} the {} points of the "
                   "outer loop (M = {:.6g}), Q_0 = outer point {} ({:.3g} from P_0){}; {} {} layers{}",
                   e->zone, ring.grid.ni, d.loops[size_t(z.inner_loop)].name, ring.map.inner_length(),
                   ring.map.reading() == OuterReading::Interpolate     ? "interpolating"
                   : ring.map.reading() == OuterReading::PointForPoint ? "point for point through"
                                                                       : "with control points",
                   ring.correspondence.outer.size(), ring.map.outer_length(), ring.correspondence.start_index,
                   ring.correspondence.start_distance, ring.correspondence.reversed ? ", outer loop reversed" : "",
                   z.layers, z.distribution, ring.thickness.limited ? "; " + ring_thickness_note(d, ring) : "");
  }
  if (const auto* e = find_event<event::NodeMapped>(state.events)) {
    if (st.rings[size_t(e->zone)].normal_columns())
      return narrate("zone {} node (i={}, j={}): normal column from ({:.6g}, {:.6g}) towards ({:.6g}, {:.6g}), wall-normal "
                     "height d_j={:.6g} -> ({:.6g}, {:.6g})",
                     e->zone, e->i, e->j, e->r.x, e->r.y, e->s.x, e->s.y, e->v, e->at.x, e->at.y);
    return narrate("zone {} node (i={}, j={}): u={:.6f} v={:.6f}, r'(u)=({:.6g}, {:.6g}), s'(u)=({:.6g}, {:.6g}) -> "
                   "P_ij=({:.6g}, {:.6g})",
                   e->zone, e->i, e->j, e->u, e->v, e->r.x, e->r.y, e->s.x, e->s.y, e->at.x, e->at.y);
  }
  if (const auto* e = find_event<event::RingChecked>(state.events)) {
    const RingZone& ring = st.rings[size_t(e->zone)];
    if (ring.normal_columns()) {
      const StructuredGrid::CellCounts n = ring.grid.cell_counts();
      return narrate("zone {} checked (normal columns): {} quads and {} fan triangles, none folded; scaled Jacobian "
                     "{:.3f}..{:.3f}, edge ratio up to {:.3g}, skewness up to {:.3f}, layer growth {:.3f}..{:.3f}",
                     e->zone, n.quads, n.triangles, ring.quality.scaled_jacobian.min,
                     ring.quality.scaled_jacobian.max, ring.quality.edge_ratio.max, ring.quality.skewness.max,
                     ring.quality.growth_ratio.min, ring.quality.growth_ratio.max);
    }
    return narrate("zone {} checked: {} quads, none folded; scaled Jacobian {:.3f}..{:.3f}, edge ratio up to {:.3g}, "
                   "skewness up to {:.3f}, layer growth {:.3f}..{:.3f}",
                   e->zone, ring.grid.cell_count(), ring.quality.scaled_jacobian.min, ring.quality.scaled_jacobian.max,
                   ring.quality.edge_ratio.max, ring.quality.skewness.max, ring.quality.growth_ratio.min,
                   ring.quality.growth_ratio.max);
  }
  return {};
}

double StructuredZonesStage::progress(const PipelineState& state) const {
  const StructuredState& st = own(state);
  const size_t zones = state.domain->zones.size();
  return zones == 0 || st.cursor.done ? 1.0 : double(st.zone) / double(zones);
}

void StructuredZonesStage::advance(PipelineState& state) const {
  StructuredState& st = own(state);
  if (st.rings.size() <= st.zone) return set_up_zone(state);
  RingZone& ring = st.rings[st.zone];
  if (ring.mapped < ring.grid.nodes.size()) return map_node(state);
  check_zone(state);
}

static LayerSpec layer_spec(const ZoneSpec& z) {
  LayerSpec spec;
  spec.layers = z.layers;
  spec.kind = z.distribution == "geometric" ? LayerKind::Geometric
              : z.distribution == "tanh"    ? LayerKind::Tanh
                                            : LayerKind::Uniform;
  if (z.first_height > 0) spec.first_height = z.first_height;
  spec.ratio = z.growth_ratio;
  spec.tanh_beta = z.tanh_beta;
  return spec;
}

void StructuredZonesStage::set_up_zone(PipelineState& state) const {
  const Domain& d = *state.domain;
  StructuredState& st = own(state);
  const std::vector<LoopSamples>& samples = state.get<SampleState>().loops;
  const ZoneSpec& z = d.zones[st.zone];
  auto fail = [&](const std::string& why) { state.fail(d.source_file + ": " + z.json_path + ": " + why); };
  RingZone ring;
  ring.zone = int(st.zone);
  const Loop& inner_loop = d.loops[size_t(z.inner_loop)];
  if (inner_loop.kind != LoopKind::Hole) return fail("the inner loop '" + inner_loop.name + "' of a ring must be a hole");
  const std::vector<Vec2>& inner = samples[size_t(z.inner_loop)].points;
  // Other loops near the ring make it thinner there (structured/ring_thickness.hpp), both for
  // offset rings and for normal columns; a ring with room round it keeps its thickness.
  auto thickness_limits = [&](double wanted, RingThicknessLimit& where) {
    std::vector<std::vector<Vec2>> others;
    std::vector<int> other_loop;
    for (size_t l = 0; l < samples.size(); ++l)
      if (int(l) != z.inner_loop) others.push_back(samples[l].points), other_loop.push_back(int(l));
    std::vector<double> limits = ring_thickness_limits(inner, wanted, others, {}, &where);
    if (where.by >= 0) where.by = other_loop[size_t(where.by)];
    return limits;
  };
  if (z.columns == "normal") {
    try {
      RingThicknessLimit where;  // the file reader sets offset_distance to the ring's thickness d_k
      const std::vector<double> limits = thickness_limits(z.offset_distance, where);
      RingZone normal = set_up_normal_ring(int(st.zone), z, inner, where.limited ? &limits : nullptr);
      normal.thickness = where;
      st.rings.push_back(std::move(normal));
    } catch (const std::invalid_argument& e) {
      return fail(e.what());
    }
    state.record(event::RingSetUp{int(st.zone)});
    return;
  }
  std::vector<Vec2> outer;
  std::optional<int> start;
  if (z.outer_loop >= 0) {
    const Loop& outer_loop = d.loops[size_t(z.outer_loop)];
    if (outer_loop.kind == LoopKind::Hole) return fail("the outer loop '" + outer_loop.name + "' of a ring must not be a hole");
    outer = samples[size_t(z.outer_loop)].points;
    ring.outer_is_domain_boundary = outer_loop.kind == LoopKind::Outer;
    if (z.outer_start >= 0) {
      if (size_t(z.outer_start) >= outer.size())
        return fail("outer_start " + std::to_string(z.outer_start) + " is past the " + std::to_string(outer.size()) +
                    " points of loop '" + outer_loop.name + "'");
      start = z.outer_start;
    }
  } else {
    // A ring with room round it takes the scalar offset, as before.
    const std::vector<double> thickness = thickness_limits(z.offset_distance, ring.thickness);
    OffsetLoop off = ring.thickness.limited ? offset_loop(inner, thickness, 8) : offset_loop(inner, z.offset_distance, 8);
    if (!off.ok()) {
      return fail(narrate("the loop offset by {} from '{}' {} (segments {} and {}): use a smaller offset",
                          z.offset_distance, inner_loop.name,
                          off.self_intersection ? "intersects itself" : "crosses the inner loop",
                          off.self_intersection ? off.self_intersection->segment_a : off.inner_crossing->segment_a,
                          off.self_intersection ? off.self_intersection->segment_b : off.inner_crossing->segment_b));
    }
    outer = off.points;
    start = 0;
  }
  ring.correspondence = match_outer_to_inner(inner, outer, start);
  // The domain's outer loop runs counter-clockwise and a hole clockwise by convention: reversing
  // it then is expected, not worth a warning.
  if (ring.correspondence.reversed && !ring.outer_is_domain_boundary)
    state.warnings.push_back(d.source_file + ": " + z.json_path + ": the outer loop ran the other way round from '" +
                             inner_loop.name + "'; it was reversed so that both run alike");
  OuterReading reading = z.outer_reading == "control-points" ? OuterReading::ControlPoints : OuterReading::Interpolate;
  // A thinned ring's outer points run point for point with the inner ones (ring_map.hpp).
  if (ring.thickness.limited) reading = OuterReading::PointForPoint;
  try {
    ring.map = RingMap(inner, ring.correspondence.outer, reading);
    ring.v = column_layer_params(ring.map, layer_spec(z));
  } catch (const std::invalid_argument& e) {
    return fail(e.what());
  }
  ring.grid.ni = ring.map.columns();
  ring.grid.nk = z.layers;
  ring.grid.periodic = true;
  ring.grid.inner_orientation = ring.map.inner_orientation();
  ring.grid.nodes.assign(size_t(ring.grid.ni) * size_t(z.layers + 1), Vec2{0, 0});
  st.rings.push_back(std::move(ring));
  state.record(event::RingSetUp{int(st.zone)});
}

RingZone set_up_normal_ring(int zone, const ZoneSpec& z, const std::vector<Vec2>& inner,
                            const std::vector<double>* max_thickness) {
  NormalColumnSpec spec;
  spec.layers = z.layers;
  spec.kind = z.distribution == "geometric" ? LayerKind::Geometric
              : z.distribution == "tanh"    ? LayerKind::Tanh
                                            : LayerKind::Uniform;
  spec.first_height = z.first_height;
  spec.ratio = z.growth_ratio;
  spec.thickness = z.offset_distance;
  spec.tanh_beta = z.tanh_beta;
  RingZone ring;
  ring.zone = zone;
  ring.normal = make_normal_columns(inner, spec, max_thickness);
  ring.grid = build_grid(ring.normal);
  std::fill(ring.grid.nodes.begin(), ring.grid.nodes.end(), Vec2{0, 0});  // mapped one step at a time
  return ring;
}

void StructuredZonesStage::map_node(PipelineState& state) const {
  StructuredState& st = own(state);
  RingZone& ring = st.rings[st.zone];
  const int ni = ring.grid.ni;
  const int i = int(ring.mapped % size_t(ni)), j = int(ring.mapped / size_t(ni));
  if (ring.normal_columns()) {
    const NormalColumns& c = ring.normal;
    // Row 0 is the inner loop's points themselves, as for the paper's map.
    const Vec2 p = j == 0 ? c.base[size_t(i)] : c.node(i, j);
    ring.grid.nodes[ring.mapped++] = p;
    if (state.recording())
      state.record(event::NodeMapped{int(st.zone), i, j, double(c.point[size_t(i)]), c.heights[size_t(i)][size_t(j)],
                                     c.base[size_t(i)], c.node(i, ring.grid.nk), p});
    return;
  }
  double u = ring.map.inner_params()[size_t(i)], v = ring.v[size_t(i)][size_t(j)];
  // Row 0 is the inner loop's points themselves (H(u_i, 0) = r'(u_i) = P_i, eq. 5): copied, not
  // recomputed, so the nodes shared with stage 1 are bit-identical.
  Vec2 p = j == 0 ? ring.map.inner()[size_t(i)] : ring.map.node(i, v);
  ring.grid.nodes[ring.mapped++] = p;
  if (state.recording()) state.record(event::NodeMapped{int(st.zone), i, j, u, v, ring.map.r(u), ring.map.s(u), p});
}

// A convex corner of the inner loop turning by more than a normal-columns fan's threshold.
static bool has_sharp_convex_corner(const std::vector<Vec2>& inner) {
  const size_t n = inner.size();
  const double o = polygon_signed_area(inner) > 0 ? 1 : -1;
  const double threshold = NormalColumnSpec{}.fan_angle_deg * std::numbers::pi / 180;
  for (size_t i = 0; i < n; ++i) {
    const Vec2 a = inner[i] - inner[(i + n - 1) % n], b = inner[(i + 1) % n] - inner[i];
    if (o * std::atan2(cross(a, b), dot2(a, b)) > threshold) return true;
  }
  return false;
}

void StructuredZonesStage::check_zone(PipelineState& state) const {
  const Domain& d = *state.domain;
  StructuredState& st = own(state);
  const std::vector<LoopSamples>& samples = state.get<SampleState>().loops;
  const size_t zone = st.zone;
  const ZoneSpec& z = d.zones[zone];
  RingZone& ring = st.rings[zone];
  ring.checked = true;
  ring.folded = find_folded_cells(ring.grid);
  ring.quality = grid_quality(ring.grid);
  auto fail = [&](const std::string& why) { state.fail(d.source_file + ": " + z.json_path + ": " + why); };
  state.record(event::RingChecked{int(zone), ring.folded.size()});
  if (!ring.folded.empty()) {
    std::string cells;
    for (size_t c = 0; c < ring.folded.size() && c < 5; ++c)
      cells += (c ? ", " : "") + std::string("(") + std::to_string(ring.folded[c].i) + ", " + std::to_string(ring.folded[c].j) + ")";
    if (ring.folded.size() > 5) cells += ", ...";
    return fail("the structured zone folds: " + std::to_string(ring.folded.size()) + " cell" +
                (ring.folded.size() == 1 ? "" : "s") + " (i, j) with a non-positive corner Jacobian: " + cells +
                (z.columns == "normal" ? std::string(" (render it to see why: fewer layers or a thinner ring)")
                 : z.outer_loop >= 0 ? std::string(" (render it to see why: fewer layers, a nearer outer loop, or outer_start)")
                 // The paper's map shears at sharp corners (a trailing edge, a blunt trailing
                 // edge's base); columns normal to the wall, which replace an offset, fan out there.
                 : has_sharp_convex_corner(ring.map.inner())
                     ? std::string(" (render it to see why: fewer layers, a smaller offset, or columns: normal)")
                     : std::string(" (render it to see why: fewer layers or a smaller offset)")));
  }
  // The outer row must not cross another loop or another ring's outer row.
  std::vector<Vec2> outer_row(ring.grid.nodes.end() - ring.grid.ni, ring.grid.nodes.end());
  if (!ring.outer_is_domain_boundary) {
    for (size_t l = 0; l < d.loops.size(); ++l) {
      if (int(l) == z.inner_loop || int(l) == z.outer_loop) continue;
      if (auto c = find_loop_crossing(outer_row, samples[l].points))
        return fail("the ring around '" + d.loops[size_t(z.inner_loop)].name + "' crosses loop '" + d.loops[l].name +
                    "' (" + d.loops[l].json_path + ")");
    }
    for (size_t o = 0; o < zone; ++o) {
      const RingZone& other = st.rings[o];
      std::vector<Vec2> other_row(other.grid.nodes.end() - other.grid.ni, other.grid.nodes.end());
      if (find_loop_crossing(outer_row, other_row))
        return fail("the ring overlaps the ring of " + d.zones[o].json_path + " (around '" +
                    d.loops[size_t(d.zones[o].inner_loop)].name + "')");
    }
  }
  if (++st.zone >= d.zones.size()) st.cursor.done = true;
}

void draw_rings(const PipelineState& state, SceneBuilder& out) {
  const StructuredState* st = state.find<StructuredState>();
  if (!st) return;
  for (const RingZone& ring : st->rings) {
    const StructuredGrid& g = ring.grid;
    const size_t ni = size_t(g.ni);
    for (int j = 0; j < g.nk; ++j)
      for (int i = 0; i < g.cells_per_row(); ++i) {
        // A cell is drawn once its four nodes are mapped (row j+1 up to column i+1).
        size_t last = size_t(j + 1) * ni + (i + 1 == g.ni ? 0 : size_t(i + 1));
        if (i + 1 == g.ni ? ring.mapped < size_t(j + 2) * ni : ring.mapped <= last) continue;
        auto c = g.cell(i, j);
        const StructuredGrid::CellKind kind = g.cell_kind(i, j);
        if (kind == StructuredGrid::CellKind::Empty) continue;
        auto triangle = [&](Vec2 a, Vec2 b, Vec2 e) {  // a fan's triangle (normal columns)
          if (g.inner_orientation < 0) out.triangle(a, b, e, Role::Triangle);
          else out.triangle(a, e, b, Role::Triangle);
        };
        if (kind == StructuredGrid::CellKind::Triangle) {
          triangle(c[0], c[2], c[3]);
          continue;
        }
        if (kind == StructuredGrid::CellKind::Pair) {
          triangle(c[0], c[1], c[3]);
          triangle(c[1], c[2], c[3]);
          continue;
        }
        if (g.inner_orientation < 0) out.quad(c[0], c[1], c[2], c[3], Role::Quad);
        else out.quad(c[0], c[3], c[2], c[1], Role::Quad);
      }
    for (const FoldedCell& f : ring.folded) {
      auto c = g.cell(f.i, f.j);
      out.polyline({c[0], c[1], c[2], c[3]}, Role::Highlight, true);
      for (Vec2 p : c) out.focus(p);  // a fold is what the figure must show
    }
  }
}

// The unit square [0,1]^2 of (u, v) as an inset (a corner panel with its own camera, Scene
// insets): the cells mapped so far, the column u = u_i being mapped and the node being mapped, so
// the figure shows H taking the square onto the ring. Nothing before the first node is mapped:
// the figure of the set-up is about the two curves r'(u) and s'(u).
static void draw_unit_square(const RingZone& ring, SceneBuilder& out) {
  if (ring.mapped == 0) return;
  const StructuredGrid& g = ring.grid;
  const size_t ni = size_t(g.ni);
  auto uv = [&](int i, int j) {
    double u = i == g.ni ? 1.0 : ring.map.inner_params()[size_t(i)];
    return Vec2{u, ring.v[size_t(i % g.ni)][size_t(j)]};
  };
  SceneBuilder square;
  for (int j = 0; j < g.nk; ++j)
    for (int i = 0; i < g.ni; ++i) {
      size_t needed = i + 1 == g.ni ? size_t(j + 2) * ni : size_t(j + 1) * ni + size_t(i + 2);
      if (ring.mapped < needed) continue;
      square.quad(uv(i, j), uv(i + 1, j), uv(i + 1, j + 1), uv(i, j + 1), Role::Quad);
    }
  square.polyline({{0, 0}, {1, 0}, {1, 1}, {0, 1}}, Role::Boundary, true);
  if (ring.mapped < g.nodes.size()) {
    int i = int((ring.mapped - 1) % ni), j = int((ring.mapped - 1) / ni);
    const double u = uv(i, j).x;
    square.segment({u, 0}, {u, 1}, Role::ActiveEdge);
    square.point(uv(i, j), Role::NewPoint);
  }
  SceneInset inset;
  inset.caption = "the unit square: H(u,v) = r'(u)(1-v) + s'(u)v";
  inset.x_axis = "u";
  inset.y_axis = "v";
  inset.corner = InsetCorner::BottomRight;
  inset.content = std::move(square).build();
  out.inset(std::move(inset));
}

// Normal columns have no unit square: the inset is one column's wall-normal heights d_j over
// j/k (the first height, the growth), with the node being mapped marked.
static void draw_column_heights(const RingZone& ring, SceneBuilder& out) {
  if (ring.mapped == 0) return;
  const StructuredGrid& g = ring.grid;
  const int i = int((ring.mapped - 1) % size_t(g.ni)), j = int((ring.mapped - 1) / size_t(g.ni));
  const std::vector<double>& d = ring.normal.heights[size_t(i)];
  SceneBuilder chart;
  std::vector<Vec2> profile;
  for (int k = 0; k <= g.nk; ++k) {
    const Vec2 p{double(k) / g.nk, d[size_t(k)] / d.back()};
    profile.push_back(p);
    chart.segment({p.x, 0}, p, Role::Bar);
  }
  chart.polyline(profile, Role::ActiveEdge, false);
  chart.polyline({{0, 0}, {1, 0}, {1, 1}, {0, 1}}, Role::Axis, true);
  chart.point(profile[size_t(j)], Role::NewPoint);
  SceneInset inset;
  inset.caption = narrate("column {}: wall-normal heights d_j (d_1 = {:.3g}, d_k = {:.3g})", i, d[1], d.back());
  inset.x_axis = "j/k";
  inset.y_axis = "d_j/d_k";
  inset.corner = InsetCorner::BottomRight;
  inset.content = std::move(chart).build();
  out.inset(std::move(inset));
}

// The columns of a ring with normal columns: every column as a segment from where it leaves its
// neighbour (its inner point; a fan's columns from the corner, or from the row they are born at)
// to its top, the fan corners marked, the column being mapped.
static void draw_normal_columns(const RingZone& ring, SceneBuilder& out) {
  const NormalColumns& c = ring.normal;
  for (int i = 0; i < c.columns(); ++i)
    out.segment(c.node(i, std::max(0, c.shared[size_t(i)] - 1)), c.node(i, ring.grid.nk), Role::ControlPolygon);
  for (int p : c.fan_corners) {
    const auto at = std::find(c.point.begin(), c.point.end(), p) - c.point.begin();
    out.point(c.base[size_t(at)], Role::Corner);
  }
  const size_t ni = size_t(ring.grid.ni);
  size_t row_start = ring.mapped == 0 ? 0 : (ring.mapped - 1) / ni * ni;
  for (size_t n = row_start; n < ring.mapped; ++n) out.point(ring.grid.nodes[n], Role::Sample);
  if (ring.mapped > 0 && ring.mapped < ring.grid.nodes.size()) {
    const int i = int((ring.mapped - 1) % ni);
    out.segment(c.base[size_t(i)], c.node(i, ring.grid.nk), Role::ActiveEdge);
    out.point(ring.grid.nodes[ring.mapped - 1], Role::NewPoint);
    out.focus(c.base[size_t(i)], c.node(i, ring.grid.nk));
  }
  draw_column_heights(ring, out);
}

void StructuredZonesStage::draw(const PipelineState& state, SceneBuilder& out) const {
  const StructuredState& st = own(state);
  draw_boundary(state, out);
  draw_rings(state, out);
  draw_sample_points(state, out);
  if (st.zone < st.rings.size() && st.rings[st.zone].normal_columns()) {
    draw_normal_columns(st.rings[st.zone], out);
  } else if (st.zone < st.rings.size()) {
    const RingZone& ring = st.rings[st.zone];
    // The outer curve s'(u) and the column being mapped: the segment r'(u_i) -> s'(u_i).
    out.curve(ring.map.outer_curve(), Role::OuterCurve);
    draw_bspline_construction(ring.map.outer_curve(), out);
    // Nodes of the row being mapped (earlier rows show as finished quads).
    const size_t ni = size_t(ring.grid.ni);
    size_t row_start = ring.mapped == 0 ? 0 : (ring.mapped - 1) / ni * ni;
    for (size_t n = row_start; n < ring.mapped; ++n) out.point(ring.grid.nodes[n], Role::Sample);
    if (ring.mapped > 0 && ring.mapped < ring.grid.nodes.size()) {
      size_t i = (ring.mapped - 1) % size_t(ring.grid.ni);
      double u = ring.map.inner_params()[i];
      out.segment(ring.map.r(u), ring.map.s(u), Role::ActiveEdge);
      out.point(ring.grid.nodes[ring.mapped - 1], Role::NewPoint);
      out.focus(ring.map.r(u), ring.map.s(u));
    }
    draw_unit_square(ring, out);
  }
}

}  // namespace hymesh

