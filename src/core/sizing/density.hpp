// The mesh density (element size) function h(x, y) of the paper (§3): the boundary sampling, the
// structured zones' inner loop and the advancing front all read the same h.
// A density is the minimum of one or more terms:
//  - constant:  h = h0;
//  - distance:  h = clamp(h0 + growth * d, hmin, hmax), d the distance to a set of points, line
//               segments (loops, lines, a wake) and boxes (0 inside one): the paper's "affine
//               function of the distance from the heads and tails", with the sources CFD
//               pre-processors offer beside points.
// Construction validates that h is positive and finite everywhere (see validate()).
// The distance to many source segments, and to many source points, is answered by a
// bounding-volume tree over them (built on the first evaluation; branches are skipped when their
// box is farther than the nearest source found so far, or so far that h reaches hmax anyway): the
// result is bit for bit that of a scan over every source. The sources must not change after the
// first evaluation (copies of a term build their own trees).
#pragma once
#include "geometry/vec.hpp"
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace hymesh {

// A bounding-volume hierarchy over source segments: a binary tree of boxes, each node covering
// a contiguous range of `order` (segments sorted by a median split of their midpoints along the
// longer box side), leaves of at most a few segments.
struct SegmentTree {
  struct Node {
    Vec2 lo, hi;                    // box of its segments (slightly inflated)
    std::uint32_t begin = 0, end = 0;  // range in order
    std::int32_t left = -1, right = -1;  // children, -1 for a leaf
  };
  std::vector<Node> nodes;  // nodes[0] is the root
  std::vector<std::uint32_t> order;
};

// Holds the lazily built tree of one term. Copying gives an empty holder: the copy's sources may
// be edited before its first evaluation, so it builds its own tree.
class LazySegmentTree {
 public:
  LazySegmentTree() : state_(std::make_unique<State>()) {}
  LazySegmentTree(const LazySegmentTree&) : LazySegmentTree() {}
  LazySegmentTree& operator=(const LazySegmentTree&) {
    state_ = std::make_unique<State>();
    return *this;
  }
  LazySegmentTree(LazySegmentTree&&) noexcept = default;
  LazySegmentTree& operator=(LazySegmentTree&&) noexcept = default;
  const SegmentTree& get(const std::vector<std::pair<Vec2, Vec2>>& segments) const;
  // The same tree over points (each a segment of length zero). One holder serves one kind.
  const SegmentTree& get(const std::vector<Vec2>& points) const;

 private:
  struct State {
    std::once_flag once;
    SegmentTree tree;
  };
  std::unique_ptr<State> state_;
};

// A rectangle source, possibly turned (a box given relative to a rotated airfoil): the distance to
// it is 0 inside, else the distance to its nearest side.
struct SourceBox {
  Vec2 center{0, 0};
  Vec2 axis{1, 0};   // unit direction of its first side
  Vec2 half{0, 0};   // half side lengths along axis and perp_left(axis)
  double distance(Vec2 p) const;
};

struct DensityTerm {
  enum class Kind { Constant, Distance };
  Kind kind = Kind::Constant;
  double h0 = 1;
  double growth = 0;  // per unit distance
  double hmin = 0;    // 0: no lower clamp
  double hmax = 0;    // 0: no upper clamp
  std::vector<Vec2> points;                // distance sources
  std::vector<std::pair<Vec2, Vec2>> segments;  // flattened source loops, lines, wakes
  std::vector<SourceBox> boxes;            // few: scanned
  std::string json_path;                   // for error messages

  double distance_to_sources(Vec2 p) const;
  double evaluate(Vec2 p) const;
  // The term's h at p when it is below `below`; otherwise some value of at least `below` (the
  // nearest-source search stops where the term could no longer go under it). evaluate(p) is
  // evaluate_below(p, infinity).
  double evaluate_below(Vec2 p, double below) const;

  // The trees over `segments` and over `points` (internal; built on first use).
  LazySegmentTree segment_index;
  LazySegmentTree point_index;

 private:
  // The distance to the nearest point source, or, when every point is at least `cap` away, some
  // value of at least `cap`; the same double as a scan over every point otherwise.
  double distance_to_points_capped(Vec2 p, double cap) const;
  // The distance to the sources, or, when every source is at least `cap` away, some value of
  // at least `cap` (the caller clamps h there anyway).
  double distance_to_sources_capped(Vec2 p, double cap) const;
};

struct DensityFunction {
  std::vector<DensityTerm> terms;

  double operator()(Vec2 p) const;
  // Throws InputError "FILE: PATH: reason" when a term can give h <= 0, NaN or inf anywhere.
  void validate(const std::string& file) const;
  // Smallest h the function can give (a lower bound), for element-count estimates.
  double lower_bound() const;
};

}  // namespace hymesh
