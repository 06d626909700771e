// Boundary sampling (see sample_boundary.hpp). The integral ∫ ds/h = ∫ |c'(t)| / h(c(t)) dt is
// tabulated with 5-point Gauss-Legendre on a fine partition of [0, 1] (refined at B-spline knots,
// where the speed |c'| may change quickly), then inverted by bisection-safeguarded Newton steps.
#include "stages/sample_boundary.hpp"
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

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

SampleBoundaryStage::SampleBoundaryStage(const PipelineState& state) {
  for (const Loop& l : state.domain->loops) total_curves_ += l.curves.size();
  start_curve(state);
}

void SampleBoundaryStage::start_curve(const PipelineState& state) {
  const Loop& loop = state.domain->loops[size_t(loop_)];
  // A loop needs at least three points: a one-curve loop (a circle) gets three segments or more.
  int min_segments = int((3 + loop.curves.size() - 1) / loop.curves.size());
  params_ = sample_parameters(loop.curves[size_t(curve_)], state.domain->density, min_segments);
  // The start of every curve but the loop's first is the previous curve's end, already placed;
  // the end of the loop's last curve is the loop's first point.
  next_ = curve_ == 0 ? 0 : 1;
  last_index_ = size_t(curve_) + 1 == loop.curves.size() ? params_.size() - 1 : params_.size();
}

void SampleBoundaryStage::advance_to_next_curve(const PipelineState& state) {
  ++curves_done_;
  const auto& loops = state.domain->loops;
  if (size_t(++curve_) >= loops[size_t(loop_)].curves.size()) {
    curve_ = 0;
    if (size_t(++loop_) >= loops.size()) { done_ = true; return; }
  }
  start_curve(state);
}

void SampleBoundaryStage::step(PipelineState& state) {
  const Loop& loop = state.domain->loops[size_t(loop_)];
  if (state.samples.size() < state.domain->loops.size()) state.samples.resize(state.domain->loops.size());
  LoopSamples& out = state.samples[size_t(loop_)];
  const Curve& c = loop.curves[size_t(curve_)];
  double t = params_[next_];
  Vec2 p = evaluate(c, t);
  bool corner = next_ == 0 || next_ + 1 == params_.size();
  if (!out.points.empty()) out.edge_curve.push_back(curve_);  // the edge from the previous point
  out.points.push_back(p);
  out.point_curve.push_back(curve_);
  out.point_t.push_back(t);
  out.is_corner.push_back(corner);
  last_point_ = p;
  has_last_ = true;
  ++placed_;
  if (state.options.narrate) {
    char buf[320];
    std::snprintf(buf, sizeof buf, "%s '%s', %s (%s): point %zu of %zu at t=%.6f (%.6g, %.6g), h=%.4g%s",
                  loop.json_path.c_str(), loop.name.c_str(), loop.curve_paths[size_t(curve_)].c_str(),
                  curve_type_name(c), next_, params_.size() - 1, t, p.x, p.y, state.domain->density(p),
                  corner ? " (curve end, kept)" : "");
    narration_ = buf;
  }
  ++next_;
  // Past the curve's last point to place: on to the next curve. The last curve of a loop may
  // have no point of its own (one segment whose ends are both placed already): it is skipped,
  // but the loop's closing edge still lies on it.
  while (!done_ && next_ >= last_index_) {
    const LoopSamples& here = state.samples[size_t(loop_)];
    if (size_t(curve_) + 1 == state.domain->loops[size_t(loop_)].curves.size() && here.edge_curve.size() < here.points.size())
      state.samples[size_t(loop_)].edge_curve.push_back(curve_);  // closing edge back to the first point
    advance_to_next_curve(state);
  }
}

double SampleBoundaryStage::progress() const {
  if (done_) return 1;
  double within = params_.empty() ? 0 : double(next_) / double(params_.size());
  return (double(curves_done_) + within) / double(std::max<size_t>(1, total_curves_));
}

void SampleBoundaryStage::draw(const PipelineState& state, SceneBuilder& out) const {
  for (const Loop& l : state.domain->loops)
    for (const Curve& c : l.curves) out.polyline(flatten(c, 32), Role::Boundary);
  for (const LoopSamples& s : state.samples)
    for (size_t i = 0; i < s.points.size(); ++i) out.point(s.points[i], s.is_corner[i] ? Role::Corner : Role::Sample);
  if (has_last_ && !done_) out.point(last_point_, Role::NewPoint);
}

}  // namespace hymesh
