// The unstructured zone end to end on every shipped domain (paper §3.2): before smoothing the
// triangulation is valid and constrained Delaunay with every boundary segment present; the final
// hybrid mesh is conforming, has no inverted element, and its area equals the area enclosed by
// the sampled boundary polygons. Degenerate boundaries (collinear points on the square,
// cocircular points on the circles) are part of the shipped domains.
#include "io/domain_json.hpp"
#include "mesh/hybrid_mesh.hpp"
#include "stages/assemble.hpp"
#include "stages/pipeline.hpp"
#include "stages/sample_boundary.hpp"
#include "stages/structured_zones.hpp"
#include "stages/step_events.hpp"
#include "stages/unstructured.hpp"
#include <catch2/catch.hpp>

using namespace hymesh;

static const std::string kSrc = HYMESH_SOURCE_DIR;
static const char* kDomains[] = {"square-hole", "annulus", "naca0012", "naca0012-8-layers", "binaca0012",
                                 "binaca0012-2-2", "binaca0012-5-2", "e211", "naca0012-zone-loop", "naca0012-density",
                                 "slot-plate"};

// Area enclosed by the sampled loops that bound the mesh: the outer loop's polygon minus every
// hole's (a ring's inner row is its hole's sampled polygon).
static double sampled_area(const PipelineState& s) {
  double a = 0;
  for (size_t l = 0; l < s.domain->loops.size(); ++l)
    if (s.domain->loops[l].kind != LoopKind::Interior) a += polygon_signed_area(s.get<SampleState>().loops[l].points);
  return a;
}

TEST_CASE("before smoothing: valid, constrained Delaunay, every boundary segment an edge", "[unstructured]") {
  for (const char* name : kDomains) {
    INFO(name);
    auto d = std::make_shared<Domain>(read_domain_file(kSrc + "/lessons/domains/" + name + ".json"));
    Pipeline p(d, PipelineOptions{false});
    p.run_to_stage_end("recover");
    REQUIRE_FALSE(p.failed());
    const ZoneBoundary* zone = zone_boundary(p.state());
    REQUIRE(zone);
    REQUIRE(zone->exists);
    const Triangulation& t = p.state().get<TriangulationState>().triangulation;
    CHECK(t.check_topology() == "");
    CHECK(t.is_locally_delaunay(true));
    for (const auto& [a, b] : p.state().get<RecoveryState>().segments) {
      CHECK(t.has_edge(a, b));
      CHECK(t.is_constrained(a, b));
    }
    // The zone's boundary points are exactly the samples and ring nodes they came from.
    const ZoneMesh* mesh = zone_mesh(p.state());
    REQUIRE(mesh);
    const AdvancingFront& front = *p.state().get<FrontState>().front;
    for (size_t k = 0; k < zone->boundary_points; ++k) CHECK(mesh->points[k] == front.points()[k]);
  }
}

TEST_CASE("the hybrid mesh of every shipped domain is conforming and fills the domain", "[unstructured]") {
  for (const char* name : kDomains) {
    INFO(name);
    auto d = std::make_shared<Domain>(read_domain_file(kSrc + "/lessons/domains/" + name + ".json"));
    Pipeline p(d, PipelineOptions{false});
    p.run_to_end();
    REQUIRE_FALSE(p.failed());
    HybridMesh m = assemble_mesh(p.state());
    CHECK(check_mesh(m) == "");
    CHECK(m.triangles.size() > 100);
    // The quality target of the unstructured zone, next to the rings too.
    MeshStats stats = mesh_stats(m);
    CHECK(stats.min_angle_deg >= 30.0);
    CHECK(stats.mean_radius_ratio >= 0.95);
    double area = mesh_area(m), expected = sampled_area(p.state());
    CHECK(std::abs(area - expected) <= 1e-9 * expected);
    // Every boundary edge lies on a domain loop (none on a ring interface).
    for (const BoundaryEdge& e : m.boundary_edges) CHECK(e.loop < int(d->loops.size()));
    // Shared interface: no two nodes coincide (check_mesh), and each ring's outer row is used by
    // both quads and triangles.
    std::vector<char> in_quad(m.nodes.size(), 0), shared(m.nodes.size(), 0);
    for (const auto& q : m.quads)
      for (int v : q) in_quad[size_t(v)] = 1;
    for (const auto& t : m.triangles)
      for (int v : t) shared[size_t(v)] = in_quad[size_t(v)];
    size_t interface_nodes = size_t(std::count(shared.begin(), shared.end(), 1));
    size_t outer_rows = 0;
    for (const RingZone& r : p.state().get<StructuredState>().rings) outer_rows += size_t(r.grid.ni);
    CHECK(interface_nodes == outer_rows);
  }
}

TEST_CASE("smoothing moves only interior nodes and keeps every triangle positive", "[unstructured]") {
  auto d = std::make_shared<Domain>(read_domain_file(kSrc + "/lessons/domains/naca0012-8-layers.json"));
  Pipeline p(d, PipelineOptions{false});
  p.run_to_stage_end("recover");
  std::vector<Vec2> before = zone_mesh(p.state())->points;
  p.run_to_end();
  const SmoothingState& u = p.state().get<SmoothingState>();
  const size_t boundary_points = zone_boundary(p.state())->boundary_points;
  REQUIRE(u.sweeps_done == 5);
  size_t moved = 0;
  for (size_t k = 0; k < before.size(); ++k) {
    if (k < boundary_points) CHECK(u.mesh.points[k] == before[k]);
    else moved += u.mesh.points[k] != before[k];
  }
  CHECK(moved > (before.size() - boundary_points) / 2);
  MeshStats s = mesh_stats(assemble_mesh(p.state()));
  CHECK(s.conforming);
  CHECK(s.min_angle_deg >= 30);
  CHECK(s.mean_radius_ratio > 0.97);
}

TEST_CASE("slot-plate: Bowyer-Watson misses boundary segments of the slot and Sloan's flips recover them", "[unstructured][recover]") {
  // Lesson 8's domain: the only shipped one where recovery flips at all.
  auto d = std::make_shared<Domain>(read_domain_file(kSrc + "/lessons/domains/slot-plate.json"));
  Pipeline p(d);
  p.run_to_stage("recover");
  std::size_t missing = 0, flips = 0, two_flip_segments = 0;
  while (!p.finished() && p.current_stage() && p.current_stage()->name() == "recover") {
    p.step();
    if (const auto* m = find_event<event::SegmentMissing>(p.events())) {
      ++missing;
      two_flip_segments += m->crossing >= 2;
    }
    flips += count_events<event::EdgeFlipped>(p.events());
  }
  REQUIRE_FALSE(p.failed());
  CHECK(missing > 5);
  CHECK(flips >= missing);
  CHECK(two_flip_segments >= 1);  // lesson 8 beat 3 flips twice for one segment
  CHECK(p.state().get<RecoveryState>().flips == int(flips));
}

TEST_CASE("the unstructured stages step, seek and batch to identical states", "[unstructured][pipeline]") {
  auto d = std::make_shared<Domain>(read_domain_file(kSrc + "/lessons/domains/square-hole.json"));
  Pipeline batch(d, PipelineOptions{false});
  std::uint64_t n = batch.run_to_end();
  Pipeline stepper(d);
  stepper.seek(n - 7);
  stepper.seek(n / 2);
  stepper.run_to_end();
  CHECK(fingerprint(stepper.state()) == fingerprint(batch.state()));
  CHECK(stepper.step_count() == n);
}

TEST_CASE("Lo's Delaunay front and Bowyer-Watson with recovery give the same triangles", "[unstructured][delaunay-front]") {
  auto sorted_triangles = [](const PipelineState& s) {
    std::vector<std::array<int, 3>> t = zone_mesh(s)->triangles;
    for (auto& v : t) {
      std::rotate(v.begin(), std::min_element(v.begin(), v.end()), v.end());  // keeps the orientation
    }
    std::sort(t.begin(), t.end());
    return t;
  };
  for (const char* name : {"square-hole", "naca0012-8-layers", "binaca0012-2-2", "e211"}) {
    INFO(name);
    auto d = std::make_shared<Domain>(read_domain_file(kSrc + "/lessons/domains/" + name + ".json"));
    PipelineOptions bw{false}, lo{false};
    lo.triangulator = PipelineOptions::Triangulator::DelaunayFront;
    Pipeline a(d, bw), b(d, lo);
    a.run_to_stage_end("recover");
    b.run_to_stage_end("recover");
    REQUIRE_FALSE(b.failed());
    CHECK(b.stages()[4].steps == 0);  // nothing to recover
    CHECK(sorted_triangles(a.state()) == sorted_triangles(b.state()));
    b.run_to_end();
    CHECK(check_mesh(assemble_mesh(b.state())) == "");
  }
}
