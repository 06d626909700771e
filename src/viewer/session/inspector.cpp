// The mesh inspector of the viewer (see inspector.hpp): assembly, per-element quality, histograms
// and the element locator. No paper equation.
#include "viewer/session/inspector.hpp"

#include "stages/assemble.hpp"
#include "stages/delaunay_stage.hpp"
#include "stages/overloaded.hpp"
#include "stages/front_stage.hpp"
#include "mesh/quality.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace hymesh::viewer {

namespace {

constexpr const char* kMinAngleTitle = "Triangle minimum angle (degrees)";
constexpr const char* kJacobianTitle = "Quad scaled Jacobian";

// p inside or on the polygon (any orientation), with a tolerance relative to its size.
bool polygon_holds(const std::vector<Vec2>& poly, Vec2 p) {
  double area2 = 0;
  for (size_t i = 0; i < poly.size(); ++i) area2 += cross(poly[i], poly[(i + 1) % poly.size()]);
  const double sign = area2 >= 0 ? 1.0 : -1.0;
  const double tol = -1e-12 * std::abs(area2);
  for (size_t i = 0; i < poly.size(); ++i) {
    const Vec2 a = poly[i], b = poly[(i + 1) % poly.size()];
    if (sign * cross(b - a, p - a) < tol) return false;
  }
  return true;
}

// The panel's histogram `name` of values, binned as the core's quality measure of that name.
QualityHistogram quality_histogram(const char* name, const char* title, const std::vector<double>& values) {
  const QualityMeasureInfo& q = *find_quality_measure(name);
  QualityHistogram h;
  static_cast<Histogram&>(h) = make_histogram(values, q.lo, q.hi, q.bins);
  h.name = name;
  h.title = title;
  return h;
}

}  // namespace

MeshInspector::MeshInspector() { clear(); }

void MeshInspector::clear() {
  mesh_ = HybridMesh{};
  quad_jacobian_.clear();
  tri_min_angle_.clear();
  tri_radius_ratio_.clear();
  histograms_ = {quality_histogram("min-angle", kMinAngleTitle, {}), quality_histogram("jacobian", kJacobianTitle, {})};
  box_ = BBox{};
  grid_nx_ = grid_ny_ = 0;
  cell_start_.clear();
  cell_items_.clear();
}

int MeshInspector::find_histogram(const std::string& name) {
  if (name == "min-angle") return 0;
  if (name == "jacobian") return 1;
  return -1;
}

void MeshInspector::build(const PipelineState& state) {
  clear();
  mesh_ = assemble_mesh(state);
  const auto& n = mesh_.nodes;
  for (const auto& q : mesh_.quads)
    quad_jacobian_.push_back(quad_quality(n[size_t(q[0])], n[size_t(q[1])], n[size_t(q[2])], n[size_t(q[3])], 1).scaled_jacobian);
  for (const auto& t : mesh_.triangles) {
    const TriangleQuality tq = triangle_quality(n[size_t(t[0])], n[size_t(t[1])], n[size_t(t[2])]);
    tri_min_angle_.push_back(tq.min_angle_deg);
    tri_radius_ratio_.push_back(tq.radius_ratio);
  }
  histograms_ = {quality_histogram("min-angle", kMinAngleTitle, tri_min_angle_),
                 quality_histogram("jacobian", kJacobianTitle, quad_jacobian_)};
  build_locator();
}

double MeshInspector::quality_value(ElementRef e) const {
  return e.kind == ElementRef::Kind::Quad ? quad_jacobian_[size_t(e.index)] : tri_min_angle_[size_t(e.index)];
}

std::vector<ElementRef> MeshInspector::elements_in_bin(int which, int bin) const {
  std::vector<ElementRef> out;
  const QualityHistogram& h = histograms_[size_t(which)];
  const bool quads = which == 1;
  const size_t count = quads ? mesh_.quads.size() : mesh_.triangles.size();
  for (size_t i = 0; i < count; ++i) {
    const ElementRef e{quads ? ElementRef::Kind::Quad : ElementRef::Kind::Triangle, int(i)};
    if (h.bin_of(quality_value(e)) == bin) out.push_back(e);
  }
  return out;
}

std::vector<Vec2> MeshInspector::corners(ElementRef e) const {
  std::vector<Vec2> out;
  if (e.kind == ElementRef::Kind::Quad)
    for (int v : mesh_.quads[size_t(e.index)]) out.push_back(mesh_.nodes[size_t(v)]);
  else
    for (int v : mesh_.triangles[size_t(e.index)]) out.push_back(mesh_.nodes[size_t(v)]);
  return out;
}

void MeshInspector::build_locator() {
  const size_t total = mesh_.element_count();
  if (total == 0) return;
  for (const Vec2& p : mesh_.nodes) box_.add(p);
  const Vec2 size = box_.size();
  // About two elements a cell, in cells as square as the box allows.
  const double cells = std::max(1.0, double(total) / 2.0);
  const double aspect = size.y > 0 && size.x > 0 ? size.x / size.y : 1.0;
  grid_nx_ = std::clamp(int(std::ceil(std::sqrt(cells * aspect))), 1, 4096);
  grid_ny_ = std::clamp(int(std::ceil(cells / grid_nx_)), 1, 4096);
  cell_w_ = size.x > 0 ? size.x / grid_nx_ : 1.0;
  cell_h_ = size.y > 0 ? size.y / grid_ny_ : 1.0;
  auto cell_range = [&](ElementRef e, int& i0, int& i1, int& j0, int& j1) {
    BBox b;
    for (Vec2 c : corners(e)) b.add(c);
    i0 = std::clamp(int((b.lo.x - box_.lo.x) / cell_w_), 0, grid_nx_ - 1);
    i1 = std::clamp(int((b.hi.x - box_.lo.x) / cell_w_), 0, grid_nx_ - 1);
    j0 = std::clamp(int((b.lo.y - box_.lo.y) / cell_h_), 0, grid_ny_ - 1);
    j1 = std::clamp(int((b.hi.y - box_.lo.y) / cell_h_), 0, grid_ny_ - 1);
  };
  std::vector<ElementRef> all;
  all.reserve(total);
  for (size_t q = 0; q < mesh_.quads.size(); ++q) all.push_back({ElementRef::Kind::Quad, int(q)});
  for (size_t t = 0; t < mesh_.triangles.size(); ++t) all.push_back({ElementRef::Kind::Triangle, int(t)});
  // Two passes (count, then fill) into one flat array.
  cell_start_.assign(size_t(grid_nx_) * size_t(grid_ny_) + 1, 0);
  for (const ElementRef& e : all) {
    int i0, i1, j0, j1;
    cell_range(e, i0, i1, j0, j1);
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) ++cell_start_[size_t(j) * size_t(grid_nx_) + size_t(i) + 1];
  }
  for (size_t k = 1; k < cell_start_.size(); ++k) cell_start_[k] += cell_start_[k - 1];
  cell_items_.resize(size_t(cell_start_.back()));
  std::vector<int> next(cell_start_.begin(), cell_start_.end() - 1);
  for (const ElementRef& e : all) {
    int i0, i1, j0, j1;
    cell_range(e, i0, i1, j0, j1);
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) cell_items_[size_t(next[size_t(j) * size_t(grid_nx_) + size_t(i)]++)] = e;
  }
}

std::optional<ElementRef> MeshInspector::element_at(Vec2 p) const {
  if (grid_nx_ == 0 || p.x < box_.lo.x || p.y < box_.lo.y || p.x > box_.hi.x || p.y > box_.hi.y) return std::nullopt;
  const int i = std::clamp(int((p.x - box_.lo.x) / cell_w_), 0, grid_nx_ - 1);
  const int j = std::clamp(int((p.y - box_.lo.y) / cell_h_), 0, grid_ny_ - 1);
  const size_t cell = size_t(j) * size_t(grid_nx_) + size_t(i);
  for (int k = cell_start_[cell]; k < cell_start_[cell + 1]; ++k)
    if (polygon_holds(corners(cell_items_[size_t(k)]), p)) return cell_items_[size_t(k)];
  return std::nullopt;
}

std::string MeshInspector::describe(ElementRef e) const {
  char buf[256];
  const std::string& zone =
      mesh_.zone_names[size_t(e.kind == ElementRef::Kind::Quad ? mesh_.quad_zone[size_t(e.index)] : mesh_.triangle_zone[size_t(e.index)])];
  if (e.kind == ElementRef::Kind::Quad) {
    const auto& q = mesh_.quads[size_t(e.index)];
    std::snprintf(buf, sizeof buf, "quad %d of %s (nodes %d %d %d %d): scaled Jacobian %.3f", e.index, zone.c_str(), q[0], q[1],
                  q[2], q[3], quad_jacobian_[size_t(e.index)]);
  } else {
    const auto& t = mesh_.triangles[size_t(e.index)];
    std::snprintf(buf, sizeof buf, "triangle %d of %s (nodes %d %d %d): min angle %.1f deg, radius ratio %.3f", e.index,
                  zone.c_str(), t[0], t[1], t[2], tri_min_angle_[size_t(e.index)], tri_radius_ratio_[size_t(e.index)]);
  }
  return buf;
}


std::vector<StepItem> step_items(const PipelineState& state) {
  std::vector<StepItem> out;
  if (state.events.empty() || state.last_step_stage < 0) return out;
  const std::string& stage = state.stages[size_t(state.last_step_stage)].name;
  // The points the stage's indices refer to: the advancing front's, the Delaunay front's, the
  // Bowyer-Watson triangulation's (also recovery's); empty when released.
  const std::vector<Vec2>* points = nullptr;
  if (stage == "front") {
    if (const FrontState* f = state.find<FrontState>(); f && f->front) points = &f->front->points();
  } else if (stage == "delaunay" || stage == "recover") {
    if (const TriangulationState* t = state.find<TriangulationState>()) {
      if (t->delaunay_front) points = &t->delaunay_front->points();
      else if (!t->triangulation.points().empty()) points = &t->triangulation.points();
    }
  }
  auto point = [&](std::int64_t i, std::optional<Vec2>& at) {
    at.reset();
    if (points && i >= 0 && std::size_t(i) < points->size()) at = (*points)[std::size_t(i)];
    return at.has_value();
  };
  auto add_point = [&](std::string label, Vec2 at) { out.push_back({StepItem::Kind::Point, std::move(label), {at}}); };
  auto add_indexed = [&](std::string label, const std::vector<std::int64_t>& ids) {
    StepItem item{ids.size() == 1 ? StepItem::Kind::Point : ids.size() == 2 ? StepItem::Kind::Edge : StepItem::Kind::Triangle,
                  std::move(label), {}};
    for (std::int64_t i : ids) {
      std::optional<Vec2> at;
      if (!point(i, at)) return;
      item.at.push_back(*at);
    }
    out.push_back(std::move(item));
  };
  for (const StepEvent& e : state.events)
    std::visit(Overloaded{
                   [&](const event::EdgeTaken& x) {
      add_indexed(fmt::format("front edge {} ({}-{})", x.id, x.a, x.b), {x.a, x.b});
                   },
                   [&](const event::CandidateTested& x) {
      std::string label = fmt::format("candidate ({:.4g}, {:.4g})", x.at.x, x.at.y);
      if (x.outcome == CandidateOutcome::Accepted) label += ": accepted";
      else label += fmt::format(": rejected, {}", candidate_outcome_name(x.outcome));
      if (x.blocker >= 0) label += fmt::format(" {}", x.blocker);
      add_point(std::move(label), x.at);
                   },
                   [&](const event::PointAccepted& x) {
      add_point(fmt::format("point {} (accepted)", x.point), x.at);
                   },
                   [&](const event::EdgeClosed& x) {
      if (x.point >= 0) add_indexed(fmt::format("point {} (closes the edge)", x.point), {x.point});
                   },
                   [&](const event::Located& x) {
      add_point(fmt::format("point {} ({:.6g}, {:.6g})", x.point, x.at.x, x.at.y), x.at);
      if (x.triangle[2] >= 0)
        add_indexed(fmt::format("triangle ({}, {}, {}), where point {} lies", x.triangle[0], x.triangle[1], x.triangle[2],
                                x.point),
                    {x.triangle[0], x.triangle[1], x.triangle[2]});
      else if (x.triangle[0] >= 0 && x.triangle[1] >= 0)
        add_indexed(fmt::format("hull edge ({}, {}), point {} outside it", x.triangle[0], x.triangle[1], x.point),
                    {x.triangle[0], x.triangle[1]});
                   },
                   [&](const event::PointSkipped& x) {
      add_point(fmt::format("point {} (skipped: coincides with point {})", x.point, x.duplicate_of), x.at);
                   },
                   [&](const event::PointDeferred& x) {
      add_point(fmt::format("point {} (deferred)", x.point), x.at);
                   },
                   [&](const event::DelaunayCandidate& x) {
      add_indexed(fmt::format("candidate point {}: {}", x.point, delaunay_front_outcome_name(x.outcome)), {x.point});
                   },
                   [&](const event::TriangleMade& x) {
      add_indexed(fmt::format("triangle ({}, {}, {}) made", x.v[0], x.v[1], x.v[2]), {x.v[0], x.v[1], x.v[2]});
                   },
                   [&](const event::SegmentPresent& x) {
      add_indexed(fmt::format("boundary segment {} ({}-{}), present", x.segment, x.a, x.b), {x.a, x.b});
                   },
                   [&](const event::SegmentMissing& x) {
      add_indexed(fmt::format("boundary segment {} ({}-{}), missing", x.segment, x.a, x.b), {x.a, x.b});
                   },
                   [&](const event::EdgeFlipped& x) {
      add_indexed(fmt::format("diagonal ({}, {}) added by the flip", x.added[0], x.added[1]), {x.added[0], x.added[1]});
      add_indexed(fmt::format("diagonal ({}, {}) removed by the flip", x.removed[0], x.removed[1]),
                  {x.removed[0], x.removed[1]});
                   },
                   [&](const event::NodeMoved& x) {
      add_point(fmt::format("node {} (moved from ({:.6g}, {:.6g}))", x.node, x.from.x, x.from.y), x.to);
                   },
                   [&](const event::MoveRefused& x) {
      add_point(fmt::format("node {} (move refused: {})", x.node, refusal_name(x.why)), x.from);
                   },
                   [&](const event::StarOptimised& x) {
      add_point(fmt::format("node {} (star optimised)", x.node), x.to);
                   },
                   [&](const event::PointPlaced& x) {
      add_point(fmt::format("point {} of loop {}", x.point, x.loop), x.at);
                   },
                   [&](const event::NodeMapped& x) {
      add_point(fmt::format("node (i={}, j={}) of zone {}", x.i, x.j, x.zone), x.at);
                   },
                   [](const auto&) {}},
               e);
  return out;
}

std::optional<std::size_t> step_item_at(const std::vector<StepItem>& items, Vec2 p, double tolerance) {
  // Points first, then edges (nearest within tolerance), then triangles (holding p, else near).
  for (StepItem::Kind kind : {StepItem::Kind::Point, StepItem::Kind::Edge, StepItem::Kind::Triangle}) {
    std::optional<std::size_t> best;
    double best_d = tolerance;
    for (std::size_t i = 0; i < items.size(); ++i) {
      const StepItem& it = items[i];
      if (it.kind != kind || it.at.empty()) continue;
      double d = 0;
      if (kind == StepItem::Kind::Point) {
        d = std::hypot(p.x - it.at[0].x, p.y - it.at[0].y);
      } else if (kind == StepItem::Kind::Edge) {
        d = point_segment_distance(p, it.at[0], it.at[1]);
      } else if (!polygon_holds(it.at, p)) {
        d = std::min({point_segment_distance(p, it.at[0], it.at[1]), point_segment_distance(p, it.at[1], it.at[2]),
                      point_segment_distance(p, it.at[2], it.at[0])});
      }
      if (d <= best_d && (!best || d < best_d)) best = i, best_d = d;
    }
    if (best) return best;
  }
  return std::nullopt;
}

}  // namespace hymesh::viewer
