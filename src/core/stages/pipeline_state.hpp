// What the stages produce and hand on, in one copyable value: the domain, the boundary samples,
// and (as the later stages land) structured grids, front points, the triangulation and the hybrid
// mesh. The Pipeline copies it for checkpoints, so it holds values, not pointers into itself
// (the domain is shared read-only).
#pragma once
#include "domain/domain.hpp"
#include "mesh/delaunay.hpp"
#include "mesh/delaunay_front.hpp"
#include "front/advancing_front.hpp"
#include "mesh/quality.hpp"
#include "structured/ring_map.hpp"
#include <optional>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace hymesh {

// Points placed on one loop, in loop order (closed: the edge back.. -> front is implied).
// Edge k runs from points[k] to points[(k + 1) % n] along curve edge_curve[k].
struct LoopSamples {
  std::vector<Vec2> points;
  std::vector<int> point_curve;   // curve the point was placed on
  std::vector<double> point_t;    // its parameter on that curve
  std::vector<bool> is_corner;    // a curve end point
  std::vector<int> edge_curve;
};

struct PipelineOptions {
  bool narrate = true;  // batch mode sets false: no narration strings are built
  int smoothing_sweeps = 5;  // Laplacian smoothing sweeps over the unstructured zone
  std::uint64_t seed = 1;    // of the randomised (BRIO) insertion order
  // bowyer-watson: incremental insertion, then boundary recovery (the standard alternative);
  // delaunay-front: Lo's Delaunay advancing-front triangulation, the paper's own (§3.2), which
  // is constrained to the zone from the start, so the recovery stage has nothing to do.
  enum class Triangulator { BowyerWatson, DelaunayFront };
  Triangulator triangulator = Triangulator::BowyerWatson;
};

// The unstructured zone (paper §3.2): the domain minus the rings. Its boundary points come first
// in every point list, loop by loop; point k of the zone is node zone_node_source[k] of the mesh
// when it is a ring node (shared, not copied), -1 otherwise.
// The first smoothing sweep drops front, triangulation, insert_order, last_insert, delaunay_front
// and recovery (in every mode, so stepping and batch states stay equal): from then on triangles
// and points are the zone, and at a million elements the dropped parts are about half the memory.
struct UnstructuredZone {
  bool exists = false;
  FrontZone zone;                        // loops with the zone on their left
  std::vector<int> loop_tag;             // per zone loop: the domain loop, or -1 - ring for a ring's outer row
  std::vector<std::pair<int, int>> ring_node;  // per boundary point: (ring, node in its grid) or (-1, -1)
  std::size_t boundary_points = 0;
  std::optional<AdvancingFront> front;
  // Delaunay insertion
  Triangulation triangulation;
  std::vector<int> insert_order;
  std::size_t inserted = 0;
  InsertResult last_insert;
  std::optional<DelaunayFront> delaunay_front;  // with Triangulator::DelaunayFront
  // Boundary recovery and hole removal
  std::vector<std::array<int, 2>> segments;  // oriented, the zone on their left
  std::size_t segments_done = 0;
  std::optional<EdgeRecovery> recovery;
  bool delaunay_restored = false, outside_removed = false;
  int recovery_flips = 0;
  // Result, then smoothing
  std::vector<std::array<int, 3>> triangles;  // counter-clockwise, into points
  std::vector<Vec2> points;                  // smoothed positions (boundary ones never move)
  int sweeps_done = 0;
};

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
};

struct PipelineState {
  std::shared_ptr<const Domain> domain;
  PipelineOptions options;
  std::vector<LoopSamples> samples;  // one per domain loop, same order
  std::vector<RingZone> rings;       // one per Domain::zones entry, once started
  UnstructuredZone unstructured;
  std::vector<std::string> warnings; // found while running (e.g. a ring's outer loop reversed)
  std::string error;                 // set by a stage that cannot go on; the pipeline stops there
};

// Exact, byte-level fingerprint of everything produced so far (hex of the doubles), for the
// determinism tests: two states with equal fingerprints hold bit-identical results.
std::string fingerprint(const PipelineState& s);

}  // namespace hymesh
