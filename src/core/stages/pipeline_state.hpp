// What the stages produce and hand on, in one copyable value: the domain, the boundary samples,
// and (as the later stages land) structured grids, front points, the triangulation and the hybrid
// mesh. The Pipeline copies it for checkpoints, so it holds values, not pointers into itself
// (the domain is shared read-only).
#pragma once
#include "domain/domain.hpp"
#include "stages/structured_map.hpp"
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
  std::vector<std::string> warnings; // found while running (e.g. a ring's outer loop reversed)
  std::string error;                 // set by a stage that cannot go on; the pipeline stops there
};

// Exact, byte-level fingerprint of everything produced so far (hex of the doubles), for the
// determinism tests: two states with equal fingerprints hold bit-identical results.
std::string fingerprint(const PipelineState& s);

}  // namespace hymesh
