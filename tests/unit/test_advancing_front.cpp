// Advancing-front interior points (paper §3.2) and the spatial grid under it: points inside the
// zone, apart from each other and from the boundary, density following h, rejection reasons,
// determinism, the point limit; the grid's queries against brute force.
#include "front/advancing_front.hpp"
#include <catch2/catch.hpp>
#include <chrono>
#include <cmath>
#include <cstring>
#include <ctime>
#include <random>

using namespace hymesh;

namespace {

DensityFunction constant_h(double h0) {
  DensityFunction h;
  h.terms.push_back(DensityTerm{});
  h.terms[0].h0 = h0;
  return h;
}

// Points on the closed polygon through `corners`, each side cut into round(∫ ds/h) pieces at
// equal increments of ∫ ds/h (a midpoint-rule table of 400 samples per side).
std::vector<Vec2> sample_polygon(const std::vector<Vec2>& corners, const DensityFunction& h) {
  std::vector<Vec2> out;
  for (std::size_t k = 0; k < corners.size(); ++k) {
    Vec2 a = corners[k], b = corners[(k + 1) % corners.size()];
    const int table = 400;
    std::vector<double> cumulative(table + 1, 0.0);
    double len = dist(a, b);
    for (int i = 0; i < table; ++i)
      cumulative[i + 1] = cumulative[i] + len / table / h(a + (b - a) * ((i + 0.5) / table));
    int n = std::max(1, int(std::lround(cumulative[table])));
    for (int j = 0; j < n; ++j) {
      double target = cumulative[table] * j / n;
      int i = int(std::upper_bound(cumulative.begin(), cumulative.end(), target) - cumulative.begin()) - 1;
      i = std::clamp(i, 0, table - 1);
      double t = (i + (target - cumulative[i]) / (cumulative[i + 1] - cumulative[i])) / table;
      out.push_back(j == 0 ? a : a + (b - a) * t);
    }
  }
  return out;
}

std::vector<Vec2> circle_cw(Vec2 c, double r, int n) {
  std::vector<Vec2> out;
  for (int i = 0; i < n; ++i) {
    double t = -2 * M_PI * i / n;
    out.push_back(c + r * Vec2{std::cos(t), std::sin(t)});
  }
  return out;
}

bool even_odd(const std::vector<std::vector<Vec2>>& loops, Vec2 p) {
  bool in = false;
  for (const auto& loop : loops)
    for (std::size_t i = 0; i < loop.size(); ++i) {
      Vec2 a = loop[i], b = loop[(i + 1) % loop.size()];
      if ((a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y)) in = !in;
    }
  return in;
}

double distance_to_boundary(const std::vector<std::vector<Vec2>>& loops, Vec2 p) {
  double best = 1e300;
  for (const auto& loop : loops)
    for (std::size_t i = 0; i < loop.size(); ++i) {
      Vec2 a = loop[i], b = loop[(i + 1) % loop.size()];
      double t = std::clamp(dot2(p - a, b - a) / dot2(b - a, b - a), 0.0, 1.0);
      best = std::min(best, dist(p, a + t * (b - a)));
    }
  return best;
}

// Runs the front to the end one step at a time and returns, for every generated point, the size
// h_p it was judged by (FrontCandidate::h of the accepted candidate).
std::vector<double> run_recording_sizes(AdvancingFront& front, const DensityFunction& h) {
  std::vector<double> sizes;
  while (!front.done()) {
    front.step(h);
    const FrontStepRecord& rec = front.last_step();
    if (rec.accepted) {
      REQUIRE(rec.new_point == front.boundary_point_count() + sizes.size());
      sizes.push_back(rec.candidates.back().h);
    }
  }
  return sizes;
}

// Every generated point inside, clear of the boundary by beta*h_p, at least alpha*h_p from every
// point generated before it and every boundary point, and h_p never above h(p).
void check_placement(const AdvancingFront& front, const FrontZone& zone, const DensityFunction& h,
                     const std::vector<double>& sizes) {
  const auto& pts = front.points();
  const double alpha = front.params().alpha, beta = front.params().beta;
  std::size_t nb = front.boundary_point_count();
  REQUIRE(sizes.size() == pts.size() - nb);
  std::size_t bad_inside = 0, bad_clearance = 0, bad_spacing = 0, bad_size = 0;
  for (std::size_t i = nb; i < pts.size(); ++i) {
    double hp = sizes[i - nb];
    if (!(hp > 0) || hp > h(pts[i])) ++bad_size;
    if (!even_odd(zone.loops, pts[i])) ++bad_inside;
    if (distance_to_boundary(zone.loops, pts[i]) < beta * hp * (1 - 1e-12)) ++bad_clearance;
    for (std::size_t j = 0; j < i; ++j)
      if (dist(pts[i], pts[j]) < alpha * hp * (1 - 1e-12)) ++bad_spacing;
  }
  CHECK(bad_size == 0);
  CHECK(bad_inside == 0);
  CHECK(bad_clearance == 0);
  CHECK(bad_spacing == 0);
}

// The largest distance, relative to h there, from a probe inside the zone (a 120 x 120 raster
// over the box) to its nearest point: a gap left by a front that stopped too early shows here.
double largest_gap(const AdvancingFront& front, const FrontZone& zone, const DensityFunction& h) {
  BBox box;
  for (const auto& loop : zone.loops)
    for (Vec2 p : loop) box.add(p);
  double worst = 0;
  for (int j = 0; j < 120; ++j)
    for (int i = 0; i < 120; ++i) {
      Vec2 q = box.lo + box.size() * Vec2{(i + 0.5) / 120, (j + 0.5) / 120};
      if (!even_odd(zone.loops, q)) continue;
      double d = 1e300;
      for (Vec2 p : front.points()) d = std::min(d, dist(p, q));
      worst = std::max(worst, d / h(q));
    }
  return worst;
}

FrontZone unit_square(const DensityFunction& h) {
  return FrontZone{{sample_polygon({{0, 0}, {1, 0}, {1, 1}, {0, 1}}, h)}};
}

}  // namespace

TEST_CASE("unit square, constant h: inside, spaced, clear of the boundary, plausible count", "[front]") {
  const double h0 = 0.1;
  DensityFunction h = constant_h(h0);
  FrontZone zone = unit_square(h);
  REQUIRE(zone.loops[0].size() == 40);
  AdvancingFront front(zone, h);
  std::vector<double> sizes = run_recording_sizes(front, h);
  REQUIRE(front.done());
  CHECK_FALSE(front.limit_reached());
  CHECK(front.front_size() == 0);
  CHECK(front.progress() == 1.0);
  check_placement(front, zone, h, sizes);
  CHECK(largest_gap(front, zone, h) < 1.0);
  // Boundary points first, bitwise the input.
  REQUIRE(front.boundary_point_count() == 40);
  CHECK(std::memcmp(front.points().data(), zone.loops[0].data(), 40 * sizeof(Vec2)) == 0);
  // Ideal vertex count of an equilateral mesh of side h: 2 / (sqrt(3) h²).
  double ideal = 2.0 / (std::sqrt(3.0) * h0 * h0);
  double total = double(front.points().size());
  INFO("points " << total << " ideal " << ideal);
  CHECK(total >= 0.3 * ideal);
  CHECK(total <= 1.5 * ideal);
  CHECK(front.generated_count() > 0);
  // Every step accepts a point, closes the edge with an existing point, or retires it.
  CHECK(front.edges_processed() == front.generated_count() + front.edges_closed() + front.edges_retired());
  CHECK(front.edges_closed() > 0);
}

TEST_CASE("the first step places the apex of the equilateral triangle on the shortest edge", "[front]") {
  DensityFunction h = constant_h(0.1);
  // Edge 2, (1,0) -> (1,0.12), is the shortest; the zone is to its left (x < 1).
  FrontZone zone{{{{0, 0}, {0.5, 0}, {1, 0}, {1, 0.12}, {1, 1}, {0, 1}}}};
  AdvancingFront front(zone, h);
  CHECK(front.front_size() == 6);
  CHECK(front.progress() == 0.0);
  REQUIRE_FALSE(front.last_step().valid);
  front.step(h);
  const FrontStepRecord& rec = front.last_step();
  REQUIRE(rec.valid);
  CHECK(rec.edge.id == 2);
  CHECK(rec.edge.a == 2);
  CHECK(rec.edge.b == 3);
  // s = h = 0.1 is inside [0.55, 1.5] * 0.12; the apex is at height sqrt(3)/2 * 0.1 to the left.
  CHECK(rec.size == Approx(0.1));
  REQUIRE(rec.candidates.size() >= 1);
  CHECK(rec.candidates[0].position.x == Approx(1 - std::sqrt(3.0) / 2 * 0.1));
  CHECK(rec.candidates[0].position.y == Approx(0.06));
  CHECK(rec.candidates[0].outcome == CandidateOutcome::Accepted);
  CHECK(rec.accepted);
  CHECK(rec.new_point == 6);
  CHECK(rec.circle_radius == Approx(0.075));
  // (2, 3) is replaced by (2, 6) and (6, 3).
  std::vector<FrontEdge> edges = front.front_edges();
  REQUIRE(edges.size() == 7);
  CHECK(edges[5].a == 2);
  CHECK(edges[5].b == 6);
  CHECK(edges[6].a == 6);
  CHECK(edges[6].b == 3);
  CHECK(front.progress() == Approx(1.0 / 8));
}

TEST_CASE("rejections carry their reason", "[front]") {
  DensityFunction h = constant_h(0.1);
  SECTION("outside, then closed by the front neighbour: a square smaller than h") {
    // All four sides have length 0.05 exactly: the tie goes to the bottom side (id 0). The size
    // is bounded to 1.3 * 0.05 (the gradation limit), the apex (0.025, 0.0563) is outside. The top corners 2 and 3 are
    // both within alpha*h of it and front neighbours of the edge's ends; the tie goes to point 2:
    // the triangle (0, 1, 2) closes the edge, (2, 1) meets (1, 2) and both leave, (0, 2) joins.
    FrontZone zone{{{{0, 0}, {0.05, 0}, {0.05, 0.05}, {0, 0.05}}}};
    AdvancingFront front(zone, h);
    front.step(h);
    const FrontStepRecord& rec = front.last_step();
    CHECK(rec.edge.id == 0);
    CHECK(rec.size == Approx(0.065));
    REQUIRE(rec.candidates.size() == 1);
    CHECK(rec.candidates[0].outcome == CandidateOutcome::Outside);
    CHECK(rec.candidates[0].position.y == Approx(std::sqrt(3.0) / 2 * 0.065));
    CHECK_FALSE(rec.accepted);
    CHECK(rec.closing_point == 2);
    CHECK(rec.cancelled_edges == 1);
    CHECK(front.edges_closed() == 1);
    std::vector<FrontEdge> edges = front.front_edges();
    REQUIRE(edges.size() == 3);
    CHECK((edges[2].a == 0 && edges[2].b == 2 && edges[2].id == 4));
    front.run(h);
    CHECK(front.generated_count() == 0);
  }
  SECTION("too close to the boundary: a strip slightly wider than the apex height") {
    FrontZone zone{{{{0, 0}, {0.1, 0}, {0.1, 0.12}, {0, 0.12}}}};
    AdvancingFront front(zone, h);
    front.step(h);
    const FrontStepRecord& rec = front.last_step();
    CHECK(rec.edge.id == 0);
    REQUIRE(rec.candidates.size() >= 1);
    CHECK(rec.candidates[0].outcome == CandidateOutcome::TooCloseToBoundary);
    CHECK(rec.candidates[0].blocker == 2);  // the top side (0.1,0.12)-(0,0.12)
    CHECK(rec.candidates[0].blocker_distance == Approx(0.12 - std::sqrt(3.0) / 2 * 0.1));
    // Both top corners are 0.06 from the apex; the tie goes to the smaller index.
    CHECK(rec.closing_point == 2);
  }
  SECTION("too close to a point: the nearest point is named") {
    FrontZone zone = unit_square(h);
    AdvancingFront front(zone, h);
    std::size_t seen = 0;
    while (!front.done()) {
      front.step(h);
      for (const FrontCandidate& c : front.last_step().candidates) {
        if (c.outcome != CandidateOutcome::TooCloseToPoint) continue;
        ++seen;
        REQUIRE(c.blocker >= 0);
        REQUIRE(std::size_t(c.blocker) < front.points().size());
        CHECK(c.blocker_distance == Approx(dist(c.position, front.points()[std::size_t(c.blocker)])));
        CHECK(c.blocker_distance < front.params().alpha * c.h);
      }
    }
    CHECK(seen > 0);
    CHECK(front.outcome_counts()[std::size_t(CandidateOutcome::TooCloseToPoint)] >= seen);
    CHECK(front.outcome_counts()[std::size_t(CandidateOutcome::Accepted)] == front.generated_count());
  }
}

TEST_CASE("square with a circular hole: no point in the hole", "[front]") {
  DensityFunction h = constant_h(0.05);
  FrontZone zone = unit_square(h);
  const Vec2 c{0.5, 0.5};
  const double r = 0.25;
  zone.loops.push_back(circle_cw(c, r, 32));
  AdvancingFront front(zone, h);
  std::vector<double> sizes = run_recording_sizes(front, h);
  REQUIRE(front.done());
  CHECK_FALSE(front.limit_reached());
  CHECK(front.generated_count() > 100);
  check_placement(front, zone, h, sizes);
  CHECK(largest_gap(front, zone, h) < 1.0);
  const double inscribed = r * std::cos(M_PI / 32);
  std::size_t in_hole = 0;
  for (std::size_t i = front.boundary_point_count(); i < front.points().size(); ++i)
    if (dist(front.points()[i], c) < inscribed + 0.5 * 0.05) ++in_hole;
  CHECK(in_hole == 0);
  CHECK(front.loop_offsets() == std::vector<std::uint32_t>{0, 80, 112});
}

TEST_CASE("graded density: more points where h is small", "[front]") {
  DensityFunction h;
  DensityTerm t;
  t.kind = DensityTerm::Kind::Distance;
  t.h0 = 0.015, t.growth = 0.25, t.hmax = 0.12, t.points = {{0, 0}};
  h.terms = {t};
  FrontZone zone = unit_square(h);
  AdvancingFront front(zone, h);
  std::vector<double> sizes = run_recording_sizes(front, h);
  REQUIRE(front.done());
  check_placement(front, zone, h, sizes);
  CHECK(largest_gap(front, zone, h) < 1.0);
  std::size_t near_corner = 0, far_corner = 0;
  for (std::size_t i = front.boundary_point_count(); i < front.points().size(); ++i) {
    Vec2 p = front.points()[i];
    if (p.x < 0.3 && p.y < 0.3) ++near_corner;
    if (p.x > 0.7 && p.y > 0.7) ++far_corner;
  }
  INFO("near " << near_corner << " far " << far_corner);
  CHECK(near_corner > 4 * far_corner);
  CHECK(far_corner > 0);
  // The count follows ∫ 2/(sqrt(3) h²) dA within the same bounds as for constant h.
  double ideal = 0;
  for (int j = 0; j < 200; ++j)
    for (int i = 0; i < 200; ++i) {
      double hp = h(Vec2{(i + 0.5) / 200, (j + 0.5) / 200});
      ideal += 2.0 / (std::sqrt(3.0) * hp * hp) / (200.0 * 200.0);
    }
  INFO("points " << front.points().size() << " ideal " << ideal);
  CHECK(double(front.points().size()) >= 0.3 * ideal);
  CHECK(double(front.points().size()) <= 1.5 * ideal);
}

TEST_CASE("concave L-shaped zone: no point outside", "[front]") {
  DensityFunction h = constant_h(0.07);
  FrontZone zone{{sample_polygon({{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}}, h)}};
  AdvancingFront front(zone, h);
  std::vector<double> sizes = run_recording_sizes(front, h);
  REQUIRE(front.done());
  check_placement(front, zone, h, sizes);
  CHECK(largest_gap(front, zone, h) < 1.0);
  std::size_t in_notch = 0;
  for (std::size_t i = front.boundary_point_count(); i < front.points().size(); ++i) {
    Vec2 p = front.points()[i];
    if (p.x > 1 && p.y > 1) ++in_notch;
  }
  CHECK(in_notch == 0);
  CHECK(front.generated_count() > 200);
  CHECK(front.outcome_counts()[std::size_t(CandidateOutcome::Outside)] +
            front.outcome_counts()[std::size_t(CandidateOutcome::TooCloseToBoundary)] > 0);
}

TEST_CASE("every rejection reason agrees with an independent check", "[front]") {
  DensityFunction h = constant_h(0.06);
  FrontZone zone{{sample_polygon({{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}}, h)}};
  zone.loops.push_back(circle_cw({0.5, 0.5}, 0.2, 20));
  AdvancingFront front(zone, h);
  std::array<std::size_t, kCandidateOutcomeCount> seen{};
  std::size_t wrong = 0;
  while (!front.done()) {
    std::vector<Vec2> before = front.points();
    front.step(h);
    for (const FrontCandidate& c : front.last_step().candidates) {
      ++seen[std::size_t(c.outcome)];
      bool in = even_odd(zone.loops, c.position);
      double to_boundary = distance_to_boundary(zone.loops, c.position);
      double to_point = 1e300;
      for (Vec2 q : before) to_point = std::min(to_point, dist(q, c.position));
      const double rb = front.params().beta * c.h, rp = front.params().alpha * c.h;
      switch (c.outcome) {
        case CandidateOutcome::Outside: wrong += in && to_boundary > 1e-9; break;
        case CandidateOutcome::TooCloseToBoundary:
          wrong += !in || !(to_boundary < rb) || c.blocker_distance != Approx(to_boundary);
          break;
        case CandidateOutcome::TooCloseToPoint:
          wrong += !in || to_boundary < rb || !(to_point < rp) || c.blocker_distance != Approx(to_point);
          break;
        case CandidateOutcome::Accepted: wrong += !in || to_boundary < rb || to_point < rp; break;
        case CandidateOutcome::PointLimit: ++wrong; break;
      }
    }
  }
  CHECK(wrong == 0);
  for (auto o : {CandidateOutcome::Accepted, CandidateOutcome::Outside, CandidateOutcome::TooCloseToBoundary,
                 CandidateOutcome::TooCloseToPoint}) {
    INFO(candidate_outcome_name(o));
    CHECK(seen[std::size_t(o)] > 0);
    CHECK(seen[std::size_t(o)] == front.outcome_counts()[std::size_t(o)]);
  }
}

TEST_CASE("determinism: runs, single steps and copies give the same points bitwise", "[front]") {
  DensityFunction h;
  DensityTerm t;
  t.kind = DensityTerm::Kind::Distance;
  t.h0 = 0.02, t.growth = 0.3, t.hmax = 0.1, t.points = {{0.3, 0.7}};
  h.terms = {t};
  FrontZone zone = unit_square(h);
  zone.loops.push_back(circle_cw({0.6, 0.4}, 0.15, 24));
  AdvancingFront first(zone, h), second(zone, h), stepped(zone, h);
  first.run(h);
  second.run(h);
  std::size_t steps = 0;
  AdvancingFront checkpoint = stepped;
  while (!stepped.done()) {
    stepped.step(h);
    if (++steps == 100) checkpoint = stepped;
  }
  REQUIRE(steps > 100);
  checkpoint.run(h);
  auto same = [](const AdvancingFront& x, const AdvancingFront& y) {
    return x.points().size() == y.points().size() &&
           std::memcmp(x.points().data(), y.points().data(), x.points().size() * sizeof(Vec2)) == 0;
  };
  CHECK(same(first, second));
  CHECK(same(first, stepped));
  CHECK(same(first, checkpoint));
  CHECK(steps == first.edges_processed());
}

TEST_CASE("max_points stops the run with the flag", "[front]") {
  DensityFunction h = constant_h(0.01);
  FrontZone zone = unit_square(h);
  FrontParams params;
  params.max_points = 400 + 250;
  AdvancingFront front(zone, h, params);
  front.run(h);
  CHECK(front.done());
  CHECK(front.limit_reached());
  CHECK(front.points().size() == params.max_points);
  CHECK(front.front_size() > 0);
  CHECK(front.last_step().candidates.back().outcome == CandidateOutcome::PointLimit);
  std::size_t before = front.edges_processed();
  front.step(h);  // no effect once stopped
  CHECK(front.edges_processed() == before);

  params.max_points = 100;  // fewer than the boundary points
  AdvancingFront tiny(zone, h, params);
  CHECK(tiny.done());
  CHECK(tiny.limit_reached());
}

TEST_CASE("bad loops are refused", "[front]") {
  DensityFunction h = constant_h(0.1);
  CHECK_THROWS_AS(AdvancingFront(FrontZone{{{{0, 0}, {1, 0}}}}, h), std::invalid_argument);
  CHECK_THROWS_AS(AdvancingFront(FrontZone{{{{0, 0}, {1, 0}, {0, NAN}}}}, h), std::invalid_argument);
  AdvancingFront empty(FrontZone{}, h);
  CHECK(empty.done());
  CHECK(empty.points().empty());
}

TEST_CASE("spatial grid queries agree with brute force", "[front][grid]") {
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> u(-0.2, 1.2);
  // A zone with a hole, including a horizontal edge through a row of cell centres (y = 0.55
  // with cells of 0.1 from y = 0) and a vertex exactly at a cell centre.
  std::vector<std::vector<Vec2>> loops = {{{0, 0}, {1, 0}, {1, 0.55}, {0.7, 0.55}, {1, 1}, {0, 1}},
                                          {{0.25, 0.25}, {0.25, 0.45}, {0.45, 0.35}}};
  std::vector<GridSegment> segs;
  for (const auto& loop : loops)
    for (std::size_t i = 0; i < loop.size(); ++i) segs.push_back({loop[i], loop[(i + 1) % loop.size()]});
  BBox box;
  box.add(Vec2{0, 0});
  box.add(Vec2{1, 1});
  SpatialGrid grid(box, 0.1);
  CHECK(grid.columns() == 10);
  grid.set_boundary(segs);
  for (int i = 0; i < 300; ++i) grid.add_point({u(rng), u(rng)});
  const std::vector<Vec2>& pts = grid.points();
  std::size_t mismatches = 0, inside_count = 0;
  std::vector<Vec2> queries;
  for (int i = 0; i < 3000; ++i) queries.push_back({u(rng), u(rng)});
  queries.push_back({0.85, 0.55});  // on the horizontal edge
  queries.push_back({0.25, 0.35});  // on the hole's vertical edge
  queries.push_back({0.55, 0.55});  // a cell centre level with the horizontal edge, inside
  for (Vec2 q : queries) {
    double r = 0.02 + 0.2 * std::abs(std::sin(q.x * 37));
    // nearest point
    std::int64_t best = -1;
    double bd = r;
    for (std::size_t i = 0; i < pts.size(); ++i)
      if (dist(q, pts[i]) < bd) bd = dist(q, pts[i]), best = std::int64_t(i);
    GridHit hp = grid.nearest_point_within(q, r);
    if (hp.index != best || (best >= 0 && hp.distance != Approx(bd))) ++mismatches;
    // nearest segment
    std::int64_t best_s = -1;
    double bs = r;
    for (std::size_t i = 0; i < segs.size(); ++i) {
      Vec2 a = segs[i].a, b = segs[i].b;
      double t = std::clamp(dot2(q - a, b - a) / dot2(b - a, b - a), 0.0, 1.0);
      double d = dist(q, a + t * (b - a));
      if (d < bs) bs = d, best_s = std::int64_t(i);
    }
    GridHit hs = grid.nearest_segment_within(q, r);
    if (hs.index != best_s) ++mismatches;
    // inside
    bool in = grid.inside(q);
    if (in != grid.inside_by_ray_casting(q)) ++mismatches;
    inside_count += in;
  }
  CHECK(mismatches == 0);
  CHECK(inside_count > 1000);
  CHECK_FALSE(grid.inside({0.85, 0.55}));
  CHECK_FALSE(grid.inside({0.25, 0.35}));
  CHECK(grid.inside({0.55, 0.55}));
  CHECK_FALSE(grid.inside({0.3, 0.35}));  // in the hole
  CHECK(grid.inside({0.2, 0.35}));
  CHECK_FALSE(grid.inside({0.9, 0.7}));   // in the notch
  CHECK_FALSE(grid.inside({1.5, 0.5}));
}

TEST_CASE("benchmark: unit square, h = 0.0015, batch run", "[.bench]") {
  for (double h0 : {0.0015, 0.001}) {
    DensityFunction h = constant_h(h0);
    FrontZone zone = unit_square(h);
    // CPU time of this process (the machine is shared), and wall time for the record.
    std::clock_t c0 = std::clock();
    auto t0 = std::chrono::steady_clock::now();
    AdvancingFront front(zone, h);
    front.run(h);
    double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    double cpu = double(std::clock() - c0) / CLOCKS_PER_SEC;
    WARN("h = " << h0 << ": " << front.points().size() << " points (" << front.generated_count()
                << " generated; " << front.edges_processed() << " edges: " << front.edges_closed()
                << " closed, " << front.edges_retired() << " retired) in " << cpu << " s CPU, "
                << wall << " s wall");
    CHECK_FALSE(front.limit_reached());
    double ideal = 2.0 / (std::sqrt(3.0) * h0 * h0);
    CHECK(double(front.points().size()) >= 0.3 * ideal);
    CHECK(cpu < 3.0);
  }
}
