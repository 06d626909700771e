// Boundary sampling (see sample_boundary.hpp). The integral ∫ ds/h = ∫ |c'(t)| / h(c(t)) dt is
// tabulated with 5-point Gauss-Legendre on a fine partition of [0, 1] (refined at B-spline knots,
// where the speed |c'| may change quickly), then inverted by bisection-safeguarded Newton steps.
#include "stages/sample_boundary.hpp"
#include "scene/curve_flattening.hpp"
#include <algorithm>
#include <array>
#include <cmath>

namespace hymesh {

namespace {
constexpr std::array<double, 5> kGaussX = {-0.9061798459386640, -0.5384693101056831, 0.0,
                                           0.5384693101056831, 0.9061798459386640};
constexpr std::array<double, 5> kGaussW = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889,
                                           0.4786286704993665, 0.2369268850561891};
}  // namespace

CurveDensityIntegral::CurveDensityIntegral(const Curve& c, const DensityFunction& h) : curve_(&c), density_(&h) {
  std::vector<double> knots_in_range;
  if (auto* b = std::get_if<BSpline>(&c))
    for (double k : b->knots)
      if (k > 0 && k < 1) knots_in_range.push_back(k);
  std::vector<double> coarse = {0.0, 1.0};
  for (int i = 1; i < 64; ++i) coarse.push_back(i / 64.0);
  coarse.insert(coarse.end(), knots_in_range.begin(), knots_in_range.end());
  std::sort(coarse.begin(), coarse.end());
  coarse.erase(std::unique(coarse.begin(), coarse.end()), coarse.end());
  constexpr int kSplit = 4;
  for (size_t i = 0; i + 1 < coarse.size(); ++i)
    for (int s = 0; s < kSplit; ++s) breaks_.push_back(coarse[i] + (coarse[i + 1] - coarse[i]) * s / kSplit);
  breaks_.push_back(1.0);
  cumulative_.assign(breaks_.size(), 0.0);
  for (size_t i = 1; i < breaks_.size(); ++i) cumulative_[i] = cumulative_[i - 1] + integrate(breaks_[i - 1], breaks_[i]);
}

double CurveDensityIntegral::integrand(double t) const {
  Vec2 p = evaluate(*curve_, t);
  return norm(derivative(*curve_, t)) / (*density_)(p);
}

double CurveDensityIntegral::integrate(double t0, double t1) const {
  double half = 0.5 * (t1 - t0), mid = 0.5 * (t0 + t1), sum = 0;
  for (int i = 0; i < 5; ++i) sum += kGaussW[i] * integrand(mid + half * kGaussX[i]);
  return sum * half;
}

double CurveDensityIntegral::parameter_at(double value) const {
  if (value <= 0) return 0;
  if (value >= total()) return 1;
  size_t i = size_t(std::upper_bound(cumulative_.begin(), cumulative_.end(), value) - cumulative_.begin());
  i = std::clamp<size_t>(i, 1, cumulative_.size() - 1);
  const double a = breaks_[i - 1], base = cumulative_[i - 1];
  double lo = a, hi = breaks_[i];
  double span = cumulative_[i] - base;
  double t = span > 0 ? lo + (hi - lo) * (value - base) / span : lo;
  // Newton on F(t) = base + ∫_a^t - value, kept inside the bracket [lo, hi] by bisection.
  for (int iter = 0; iter < 60; ++iter) {
    double f = base + integrate(a, t) - value;
    if (f > 0) hi = t; else lo = t;
    double df = integrand(t);
    double next = df > 0 ? t - f / df : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::abs(next - t) <= 1e-15 * std::max(1.0, std::abs(t))) { t = next; break; }
    t = next;
  }
  return t;
}

std::vector<double> sample_parameters(const Curve& c, const DensityFunction& h, int min_segments) {
  CurveDensityIntegral integral(c, h);
  long n = std::max(long(min_segments), std::lround(integral.total()));
  std::vector<double> params(size_t(n) + 1);
  params[0] = 0;
  params[size_t(n)] = 1;
  for (long k = 1; k < n; ++k) params[size_t(k)] = integral.parameter_at(integral.total() * double(k) / double(n));
  return params;
}

namespace {

// Positions the cursor on the current curve: the start of every curve but the loop's first is
// the previous curve's end, already placed; the end of the loop's last curve is the loop's first
// point.
void start_curve(const Domain& d, SampleState& s) {
  const std::vector<double>& params = s.params[size_t(s.loop)][size_t(s.curve)];
  s.next = s.curve == 0 ? 0 : 1;
  s.last_index = size_t(s.curve) + 1 == d.loops[size_t(s.loop)].curves.size() ? params.size() - 1 : params.size();
}

void advance_to_next_curve(const Domain& d, SampleState& s) {
  ++s.curves_done;
  if (size_t(++s.curve) >= d.loops[size_t(s.loop)].curves.size()) {
    s.curve = 0;
    if (size_t(++s.loop) >= d.loops.size()) {
      s.cursor.done = true;
      return;
    }
  }
  start_curve(d, s);
}

}  // namespace

void SampleBoundaryStage::set_up(PipelineState& state) const {
  const Domain& d = *state.domain;
  SampleState& s = own(state);
  s.loops.resize(d.loops.size());
  s.params.resize(d.loops.size());
  for (size_t l = 0; l < d.loops.size(); ++l) {
    const Loop& loop = d.loops[l];
    // A loop needs at least three points: a one-curve loop (a circle) gets three segments or more.
    const int min_segments = int((3 + loop.curves.size() - 1) / loop.curves.size());
    for (const Curve& c : loop.curves) {
      s.params[l].push_back(sample_parameters(c, d.density, min_segments));
      s.total_points += s.params[l].back().size() - 1;
    }
    s.total_curves += loop.curves.size();
  }
  start_curve(d, s);
  state.record(event::SetUp{name()});
}

void SampleBoundaryStage::advance(PipelineState& state) const {
  const Domain& d = *state.domain;
  SampleState& s = own(state);
  const Loop& loop = d.loops[size_t(s.loop)];
  LoopSamples& out = s.loops[size_t(s.loop)];
  const Curve& c = loop.curves[size_t(s.curve)];
  const std::vector<double>& params = s.params[size_t(s.loop)][size_t(s.curve)];
  const double t = params[s.next];
  const Vec2 p = evaluate(c, t);
  const bool corner = s.next == 0 || s.next + 1 == params.size();
  if (!out.points.empty()) out.edge_curve.push_back(s.curve);  // the edge from the previous point
  out.points.push_back(p);
  out.point_curve.push_back(s.curve);
  out.point_t.push_back(t);
  out.is_corner.push_back(corner);
  state.record(event::PointPlaced{s.loop, s.curve, out.points.size() - 1, s.next, params.size() - 1, t, p, corner});
  ++s.next;
  // Past the curve's last point to place: on to the next curve. The last curve of a loop may
  // have no point of its own (one segment whose ends are both placed already): it is skipped,
  // but the loop's closing edge still lies on it.
  while (!s.cursor.done && s.next >= s.last_index) {
    LoopSamples& here = s.loops[size_t(s.loop)];
    if (size_t(s.curve) + 1 == d.loops[size_t(s.loop)].curves.size() && here.edge_curve.size() < here.points.size())
      here.edge_curve.push_back(s.curve);  // closing edge back to the first point
    advance_to_next_curve(d, s);
  }
}

std::string SampleBoundaryStage::describe(const PipelineState& state) const {
  const Domain& d = *state.domain;
  const SampleState& s = own(state);
  if (find_event<event::SetUp>(state.events))
    return narrate("sampling set up: {} loops, {} curves; n = max(1, round(\u222b ds/h)) per curve gives {} points",
                   d.loops.size(), s.total_curves, s.total_points);
  const auto* e = find_event<event::PointPlaced>(state.events);
  if (!e) return {};
  const Loop& loop = d.loops[size_t(e->loop)];
  const Curve& c = loop.curves[size_t(e->curve)];
  return narrate("{} '{}', {} ({}): point {} of {} at t={:.6f} ({:.6g}, {:.6g}), h={:.4g}{}", loop.json_path, loop.name,
                 loop.curve_paths[size_t(e->curve)], curve_type_name(c), e->on_curve, e->of, e->t, e->at.x, e->at.y,
                 d.density(e->at), e->corner ? " (curve end, kept)" : "");
}

double SampleBoundaryStage::progress(const PipelineState& state) const {
  const SampleState& s = own(state);
  if (s.cursor.done) return 1;
  if (!s.cursor.set_up) return 0;
  const auto& params = s.params[size_t(s.loop)][size_t(s.curve)];
  double within = params.empty() ? 0 : double(s.next) / double(params.size());
  return (double(s.curves_done) + within) / double(std::max<size_t>(1, s.total_curves));
}

void draw_boundary(const PipelineState& state, SceneBuilder& out) {
  for (const Loop& l : state.domain->loops)
    for (const Curve& c : l.curves) out.curve(c, Role::Boundary);
}

void draw_sample_points(const PipelineState& state, SceneBuilder& out) {
  for (const LoopSamples& s : state.get<SampleState>().loops)
    for (size_t i = 0; i < s.points.size(); ++i) out.point(s.points[i], s.is_corner[i] ? Role::Corner : Role::Sample);
}

void draw_bspline_construction(const Curve& c, SceneBuilder& out) {
  const auto* s = std::get_if<BSpline>(&c);
  if (!s) return;
  // A periodic spline stores its first p control points again at the end.
  const size_t unique = s->periodic ? s->ctrl.size() - size_t(s->degree) : s->ctrl.size();
  const std::vector<Vec2> polygon(s->ctrl.begin(), s->ctrl.begin() + std::ptrdiff_t(unique));
  out.polyline(polygon, Role::ControlPolygon, s->periodic);
  for (Vec2 q : polygon) out.point(q, Role::ControlPolygon);
  std::vector<double> knots = bspline_domain_knots(*s);
  if (s->periodic && knots.size() > 1) knots.pop_back();  // t = 1 is t = 0 again
  for (double t : knots) out.point(evaluate(c, t), Role::Knot);
}

void SampleBoundaryStage::draw(const PipelineState& state, SceneBuilder& out) const {
  draw_boundary(state, out);
  for (const Loop& l : state.domain->loops)
    for (const Curve& c : l.curves) draw_bspline_construction(c, out);
  draw_sample_points(state, out);
  if (const auto* e = find_event<event::PointPlaced>(state.events); e && !own(state).cursor.done) {
    out.point(e->at, Role::NewPoint);
    out.focus(e->at);
  }
}

}  // namespace hymesh
