// Unit tests of the point quadtree (paper §3.2; the index of the advancing front's spatial grid
// and of Lo's Delaunay front): nearest-within and all-within queries against brute force on
// uniform, graded, clustered, duplicate and lattice point sets, with points outside the cells;
// the nearest-first leaf order and its stopping distance; the leaves a box meets; removal;
// splits on overflow (recursive, stopped by the depth limit); copies.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <random>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "geometry/point_quadtree.hpp"

using namespace hymesh;

namespace {

// Fixed sequences: mt19937_64 is specified exactly; doubles in [0, 1) from its top 53 bits.
struct TestRng {
  std::mt19937_64 engine;
  explicit TestRng(std::uint64_t seed) : engine(seed) {}
  std::uint64_t next() { return engine(); }
  double uniform() { return double(engine() >> 11) * 0x1.0p-53; }
};

// Point sets over about [0, 1]^2; `outside` ones reach beyond it on every side.
std::vector<Vec2> point_set(const std::string& kind, std::size_t n, TestRng& rng) {
  std::vector<Vec2> pts;
  for (std::size_t i = 0; i < n; ++i) {
    if (kind == "uniform") {
      pts.push_back({rng.uniform(), rng.uniform()});
    } else if (kind == "graded") {  // spacing growing geometrically away from the corner (0, 0)
      double r = 1e-6 * std::pow(1e6, rng.uniform()), t = 1.5707963 * rng.uniform();
      pts.push_back({r * std::cos(t), r * std::sin(t)});
    } else if (kind == "clustered") {  // five tight blobs
      const double cx[] = {0.1, 0.5, 0.52, 0.9, 0.3}, cy[] = {0.2, 0.5, 0.51, 0.8, 0.9};
      std::size_t k = rng.next() % 5;
      pts.push_back({cx[k] + 1e-4 * (rng.uniform() - 0.5), cy[k] + 1e-4 * (rng.uniform() - 0.5)});
    } else if (kind == "duplicates") {  // a dozen distinct positions, each many times
      std::size_t k = rng.next() % 12;
      pts.push_back({0.08 * double(k), 0.5 + 0.03 * double(k % 3)});
    } else if (kind == "lattice") {  // every query has ties
      pts.push_back({0.05 * double(i % 21), 0.05 * double(i / 21)});
    } else {  // outside
      pts.push_back({-2 + 5 * rng.uniform(), -2 + 5 * rng.uniform()});
    }
  }
  return pts;
}

struct Config {
  const char* name;
  Vec2 origin, cell;
  int columns, rows, capacity, depth;
};
const Config kConfigs[] = {
    {"one cell, capacity 16", {0, 0}, {1, 1}, 1, 1, 16, 40},
    {"7 x 5 cells, capacity 8", {0, 0}, {1.0 / 7, 0.2}, 7, 5, 8, 24},
    {"3 x 3 cells, capacity 1", {0.1, 0.1}, {0.3, 0.3}, 3, 3, 1, 30},
};

GridHit brute_nearest(const std::vector<Vec2>& pts, const std::vector<bool>& in, Vec2 p, double r) {
  GridHit hit;
  double best = r * r;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (!in[i]) continue;
    Vec2 d = pts[i] - p;
    double d2 = dot2(d, d);
    if (d2 < r * r && (!hit.found() || d2 < best)) best = d2, hit.index = std::int64_t(i);
  }
  if (hit.found()) hit.distance = std::sqrt(best);
  return hit;
}

// Every query against brute force over the points flagged `in`.
void check_queries(const PointQuadtree& tree, const std::vector<Vec2>& pts, const std::vector<bool>& in, TestRng& rng,
                   std::vector<PointQuadtree::QueuedNode>& heap) {
  std::size_t mismatches = 0;
  for (int k = 0; k < 300; ++k) {
    // Queries near the points (and exactly on some), and anywhere around the box.
    Vec2 p = k % 3 == 0 ? pts[rng.next() % pts.size()]
                        : (k % 3 == 1 ? pts[rng.next() % pts.size()] + 1e-3 * Vec2{rng.uniform() - 0.5, rng.uniform() - 0.5}
                                      : Vec2{-2.5 + 6 * rng.uniform(), -2.5 + 6 * rng.uniform()});
    const double r = k % 7 == 0 ? 10.0 : std::pow(10.0, -5 + 5 * rng.uniform());
    GridHit want = brute_nearest(pts, in, p, r), got = tree.nearest_within(p, r);
    if (got.index != want.index || got.distance != want.distance) ++mismatches;

    std::map<std::uint32_t, double> all;
    tree.for_each_within(p, r, [&](std::uint32_t i, double d) {
      if (all.count(i)) ++mismatches;  // reported twice
      all[i] = d;
    });
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const double d = dist(pts[i], p);
      const bool within = in[i] && dot2(pts[i] - p, pts[i] - p) < r * r;
      if (within != (all.count(std::uint32_t(i)) == 1)) ++mismatches;
      if (within && all[std::uint32_t(i)] != Approx(d)) ++mismatches;
    }

    // Nearest first, the bound shrinking to the best distance so far: the nearest point (ties
    // to the smaller index), leaves in non-decreasing order of their points' lower bound.
    GridHit nf;
    double best2 = std::numeric_limits<double>::infinity();
    std::set<std::uint32_t> seen;
    const double unseen2 = tree.visit_leaves_nearest_first(p, heap, [&](std::int32_t leaf) {
      tree.for_each_in_leaf(leaf, [&](std::uint32_t i, Vec2 q) {
        seen.insert(i);
        double d2 = dot2(q - p, q - p);
        if (d2 < best2 || (d2 == best2 && std::int64_t(i) < nf.index)) best2 = d2, nf.index = i;
      });
      return best2;
    });
    GridHit want_all = brute_nearest(pts, in, p, std::numeric_limits<double>::infinity());
    if (nf.index != want_all.index) ++mismatches;
    for (std::size_t i = 0; i < pts.size(); ++i)
      if (in[i] && dot2(pts[i] - p, pts[i] - p) < unseen2 && !seen.count(std::uint32_t(i))) ++mismatches;
    if (want_all.found() && !(unseen2 >= best2)) ++mismatches;
  }
  CHECK(mismatches == 0);
}

}  // namespace

TEST_CASE("nearest within r, all within r and nearest first agree with brute force", "[quadtree]") {
  std::uint64_t seed = 0;
  for (const Config& c : kConfigs)
    for (const char* kind : {"uniform", "graded", "clustered", "duplicates", "lattice", "outside"}) {
      INFO(c.name << ", " << kind << " points");
      TestRng rng(++seed);
      std::vector<Vec2> pts = point_set(kind, 441, rng);
      PointQuadtree tree(c.origin, c.cell, c.columns, c.rows, c.capacity, c.depth);
      for (std::size_t i = 0; i < pts.size(); ++i) REQUIRE(tree.insert(pts[i]) == i);
      CHECK(tree.points() == pts);
      CHECK(tree.size() == pts.size());
      std::vector<PointQuadtree::QueuedNode> heap;
      std::vector<bool> in(pts.size(), true);
      check_queries(tree, pts, in, rng, heap);

      // Remove every third point (and one twice): queries see only the others.
      for (std::size_t i = 0; i < pts.size(); i += 3) {
        CHECK(tree.remove(std::uint32_t(i)));
        in[i] = false;
      }
      CHECK_FALSE(tree.remove(0));
      CHECK_FALSE(tree.remove(std::uint32_t(pts.size())));
      CHECK(tree.size() == pts.size() - (pts.size() + 2) / 3);
      CHECK(tree.points() == pts);  // numbers and coordinates are kept
      check_queries(tree, pts, in, rng, heap);
    }
}

TEST_CASE("the leaves a box meets hold every point in the box", "[quadtree]") {
  for (const Config& c : kConfigs) {
    INFO(c.name);
    TestRng rng(7);
    std::vector<Vec2> pts = point_set("outside", 500, rng);
    std::vector<Vec2> more = point_set("clustered", 500, rng);
    pts.insert(pts.end(), more.begin(), more.end());
    PointQuadtree tree(c.origin, c.cell, c.columns, c.rows, c.capacity, c.depth);
    for (Vec2 p : pts) tree.insert(p);
    for (std::size_t i = 0; i < pts.size(); i += 2) tree.remove(std::uint32_t(i));  // leaves stay
    std::size_t mismatches = 0;
    for (int k = 0; k < 200; ++k) {
      BBox box;
      box.add(Vec2{-2.5 + 6 * rng.uniform(), -2.5 + 6 * rng.uniform()});
      box.add(k % 4 == 0 ? box.lo : Vec2{box.lo.x + 0.3 * rng.uniform(), box.lo.y + 0.3 * rng.uniform()});
      std::set<std::int32_t> leaves;
      tree.for_each_leaf_meeting(box, [&](std::int32_t leaf) {
        if (!leaves.insert(leaf).second) ++mismatches;  // met twice
      });
      std::set<std::uint32_t> found;
      for (std::int32_t leaf : leaves) tree.for_each_in_leaf(leaf, [&](std::uint32_t i, Vec2) { found.insert(i); });
      for (std::size_t i = 1; i < pts.size(); i += 2)
        if (box.contains(pts[i]) && !found.count(std::uint32_t(i))) ++mismatches;
    }
    CHECK(mismatches == 0);
  }
}

TEST_CASE("a leaf splits when it overflows, into quadrants, down to the depth limit", "[quadtree]") {
  auto leaf_sizes = [](const PointQuadtree& tree) {
    BBox all;
    all.add(Vec2{-1e9, -1e9});
    all.add(Vec2{1e9, 1e9});
    std::vector<std::size_t> sizes;
    tree.for_each_leaf_meeting(all, [&](std::int32_t leaf) {
      std::size_t n = 0;
      tree.for_each_in_leaf(leaf, [&](std::uint32_t, Vec2) { ++n; });
      sizes.push_back(n);
    });
    return sizes;
  };
  PointQuadtree tree({0, 0}, {1, 1}, 1, 1, 4, 10);
  CHECK(tree.node_count() == 0);
  tree.insert({0.1, 0.1});
  CHECK(tree.node_count() == 1);
  tree.insert({0.9, 0.1});
  tree.insert({0.1, 0.9});
  tree.insert({0.9, 0.9});
  CHECK(tree.node_count() == 1);  // at the capacity
  tree.insert({0.6, 0.6});
  CHECK(tree.node_count() == 5);  // one split: four leaves of 1, 1, 1, 2 points
  std::vector<std::size_t> sizes = leaf_sizes(tree);
  std::sort(sizes.begin(), sizes.end());
  CHECK(sizes == std::vector<std::size_t>{1, 1, 1, 2});

  // Five points in one eighth of the box: the split goes on in the quadrant that is still full.
  PointQuadtree deep({0, 0}, {1, 1}, 1, 1, 4, 10);
  for (int i = 0; i < 5; ++i) deep.insert({0.01 + 0.02 * i, 0.01 + 0.01 * i});
  CHECK(deep.node_count() > 5);
  for (std::size_t n : leaf_sizes(deep)) CHECK(n <= 4);

  // Coincident points: split down to the depth limit, then they share a leaf.
  PointQuadtree same({0, 0}, {1, 1}, 1, 1, 4, 10);
  for (int i = 0; i < 9; ++i) same.insert({0.3, 0.3});
  CHECK(same.node_count() == 1 + 4 * 10);
  sizes = leaf_sizes(same);
  CHECK(*std::max_element(sizes.begin(), sizes.end()) == 9);
  CHECK(same.nearest_within({0.3, 0.3}, 1).index == 0);  // ties: the smallest index
}

TEST_CASE("points outside the cells go to the border cells and are found", "[quadtree]") {
  PointQuadtree tree({0, 0}, {1, 1}, 2, 2, 2, 20);
  CHECK(tree.column_of(-5) == 0);
  CHECK(tree.column_of(7) == 1);
  CHECK(tree.row_of(std::nan("")) == 0);
  const std::vector<Vec2> pts{{-3, -3}, {5, -1}, {-1, 6}, {4, 4}, {4.5, 4}, {4, 4.5}, {0.5, 0.5}};
  for (Vec2 p : pts) tree.insert(p);
  for (std::size_t i = 0; i < pts.size(); ++i) {
    GridHit hit = tree.nearest_within(pts[i], 0.1);
    CHECK(hit.index == std::int64_t(i));
    CHECK(hit.distance == 0);
  }
  CHECK(tree.nearest_within({3.9, 4.1}, 0.2).index == 3);
  CHECK_FALSE(tree.nearest_within({2.5, 2.5}, 1).found());
  CHECK_FALSE(tree.nearest_within({4, 4}, 0).found());  // nothing is closer than 0
}

TEST_CASE("copies are independent; a default tree refuses points", "[quadtree]") {
  PointQuadtree tree({0, 0}, {1, 1}, 1, 1, 2, 20);
  for (int i = 0; i < 10; ++i) tree.insert({0.1 * i, 0.05 * i});
  PointQuadtree copy = tree;
  copy.insert({0.55, 0.25});
  copy.remove(3);
  CHECK(tree.size() == 10);
  CHECK(copy.size() == 10);
  CHECK(tree.nearest_within({0.3, 0.15}, 0.01).index == 3);
  CHECK_FALSE(copy.nearest_within({0.3, 0.15}, 0.01).found());
  CHECK(copy.nearest_within({0.55, 0.25}, 0.01).index == 10);
  CHECK_FALSE(tree.nearest_within({0.55, 0.25}, 0.01).found());
  PointQuadtree none;
  CHECK_THROWS_AS(none.insert({0, 0}), std::logic_error);
  CHECK_FALSE(none.nearest_within({0, 0}, 1).found());
}
