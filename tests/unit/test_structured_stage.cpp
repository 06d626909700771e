// The structured zones stage (paper §3.1) inside the pipeline: inner-row nodes are the sampled
// points, the assembled quad mesh is valid and conforming, a first height is honoured, a folding
// set-up is reported (not meshed), and the mesh area matches its boundary.
#include "io/domain_json.hpp"
#include "io/scene_filter.hpp"
#include "mesh/hybrid_mesh.hpp"
#include "stages/assemble.hpp"
#include "stages/pipeline.hpp"
#include "stages/sample_boundary.hpp"
#include "stages/structured_zones.hpp"
#include <catch2/catch.hpp>

using namespace hymesh;
using nlohmann::json;

static const std::string kSrc = HYMESH_SOURCE_DIR;

static std::shared_ptr<const Domain> load(const std::string& name) {
  return std::make_shared<Domain>(read_domain_file(kSrc + "/lessons/domains/" + name + ".json"));
}

static double boundary_area(const HybridMesh& m) {
  double a = 0;
  for (const BoundaryEdge& e : m.boundary_edges) a += 0.5 * cross(m.nodes[size_t(e.a)], m.nodes[size_t(e.b)]);
  return a;
}

static json annulus_ring(int layers, int outer_start = -1) {
  json doc = json::parse(R"({
    "loops": [
      {"name": "outer", "kind": "outer", "curves": [{"type": "circle", "center": [0, 0], "radius": 2}]},
      {"name": "inner", "kind": "hole", "curves": [{"type": "circle", "center": [0, 0], "radius": 1, "ccw": false}]}],
    "density": {"h": 0.1},
    "zones": [{"inner": "inner", "outer": "outer"}]})");
  doc["zones"][0]["layers"] = layers;
  if (outer_start >= 0) doc["zones"][0]["outer_start"] = outer_start;
  return doc;
}

TEST_CASE("pure structured NACA0012: quads only, valid, inner row is the sampled profile", "[structured]") {
  auto d = load("naca0012-structured");
  Pipeline p(d, PipelineOptions{false});
  p.run_to_end();
  REQUIRE_FALSE(p.failed());
  const PipelineState& s = p.state();
  const auto& rings = s.get<StructuredState>().rings;
  REQUIRE(rings.size() == 1);
  const RingZone& ring = rings[0];
  const LoopSamples& profile = s.get<SampleState>().loops[1];
  REQUIRE(ring.grid.ni == int(profile.points.size()));
  for (int i = 0; i < ring.grid.ni; ++i) CHECK(ring.grid.node(i, 0) == profile.points[size_t(i)]);  // bitwise
  CHECK(ring.folded.empty());
  HybridMesh m = assemble_mesh(s);
  CHECK(m.triangles.empty());
  CHECK(m.quads.size() == size_t(ring.grid.ni * ring.grid.nk));
  CHECK(check_mesh(m) == "");
  MeshStats st = mesh_stats(m);
  CHECK(st.conforming);
  CHECK(st.min_scaled_jacobian > 0);
  CHECK(mesh_area(m) == Approx(boundary_area(m)).epsilon(1e-9));
}

TEST_CASE("a first layer height is honoured within 1 percent", "[structured]") {
  auto d = load("naca0012-8-layers");
  Pipeline p(d, PipelineOptions{false});
  p.run_to_end();
  REQUIRE_FALSE(p.failed());
  const StructuredGrid& g = p.state().get<StructuredState>().rings[0].grid;
  double h1 = d->zones[0].first_height;
  for (int i = 0; i < g.ni; i += 7) CHECK(dist(g.node(i, 0), g.node(i, 1)) == Approx(h1).epsilon(0.01));
  HybridMesh m = assemble_mesh(p.state());
  CHECK(check_mesh(m) == "");
  // The ring's outer row is the interface to the triangles: shared nodes, no boundary there.
  CHECK(m.triangles.size() > 0);
  CHECK(m.loop_names.size() == d->loops.size());
  CHECK(mesh_area(m) == Approx(boundary_area(m)).epsilon(1e-9));
}

TEST_CASE("concentric circles: nodes on circles between the two loops", "[structured]") {
  auto d = std::make_shared<Domain>(parse_domain(annulus_ring(5), "annulus-ring.json", "."));
  Pipeline p(d, PipelineOptions{false});
  p.run_to_end();
  REQUIRE_FALSE(p.failed());
  const StructuredGrid& g = p.state().get<StructuredState>().rings[0].grid;
  for (int j = 0; j <= g.nk; ++j)
    for (int i = 0; i < g.ni; ++i) CHECK(norm(g.node(i, j)) == Approx(1.0 + j / 5.0).epsilon(1e-4));
  CHECK(check_mesh(assemble_mesh(p.state())) == "");
}

TEST_CASE("a folding zone is reported with its cells, not meshed", "[structured]") {
  // u = 0 on the outer circle put half way round from u = 0 on the inner one: the columns cross.
  auto d = std::make_shared<Domain>(parse_domain(annulus_ring(3, 63), "fold.json", "."));
  Pipeline p(d, PipelineOptions{false});
  p.run_to_end();
  REQUIRE(p.failed());
  CHECK(p.state().error.find("fold.json: zones[0]: the structured zone folds") != std::string::npos);
  CHECK(p.state().error.find("(i, j)") != std::string::npos);
  CHECK_FALSE(p.state().get<StructuredState>().rings[0].folded.empty());
  // The folded zone can still be drawn, with the folded cells highlighted.
  Scene sc = p.draw();
  CHECK(std::any_of(sc.segments.begin(), sc.segments.end(), [](const SceneSegment& s) { return s.role == Role::Highlight; }));
}

TEST_CASE("structured stepping, seeking and batch agree bit for bit", "[structured][pipeline]") {
  auto d = load("naca0012-8-layers");
  Pipeline batch(d, PipelineOptions{false});
  std::uint64_t n = batch.run_to_end();
  Pipeline seeker(d);
  seeker.seek(n / 2);
  seeker.seek(n / 3);
  seeker.seek(n);
  CHECK(fingerprint(seeker.state()) == fingerprint(batch.state()));
}

TEST_CASE("the H mapping draws the (u, v) unit square as an inset, not in the picture's world", "[structured][scene]") {
  auto d = std::make_shared<Domain>(parse_domain(annulus_ring(4), "annulus.json", "."));
  Pipeline p(d);
  p.run_to_stage("structured");
  const std::uint64_t start = p.step_count();
  p.seek(start + 1);  // the set-up: nothing mapped yet, no square
  CHECK(p.draw().insets.empty());
  p.seek(start + 150);
  const Scene scene = p.draw();
  REQUIRE(scene.insets.size() == 1);
  const SceneInset& inset = scene.insets[0];
  CHECK(inset.caption == "the unit square: H(u,v) = r'(u)(1-v) + s'(u)v");
  CHECK(inset.x_axis == "u");
  CHECK(inset.y_axis == "v");
  CHECK(inset.corner == InsetCorner::BottomRight);
  CHECK_FALSE(inset.content.quads.empty());
  CHECK(inset.content.points.size() == 1);  // the node being mapped
  const BBox square = inset.content.bounds();
  CHECK(square.lo == Vec2{0, 0});
  CHECK(square.hi == Vec2{1, 1});
  // The main picture is the domain and the ring only: its bounds (what the fit and follow
  // cameras frame) stay inside the domain; the square used to be drawn to the right of the ring.
  // (within 1 % of its size: the control polygon of s'(u) reaches a little outside the curve).
  const BBox domain = d->bounds();
  const BBox main = scene.bounds();
  const double slack = 0.01 * std::max(domain.size().x, domain.size().y);
  CHECK(main.hi.x <= domain.hi.x + slack);
  CHECK(main.lo.x >= domain.lo.x - slack);
  CHECK(main.hi.y <= domain.hi.y + slack);
  CHECK(main.lo.y >= domain.lo.y - slack);
  for (const SceneLabel& l : scene.labels) CHECK(l.text.find("unit square") == std::string::npos);
  // The snapshot text carries the inset; the layer filter keeps it whole (labels off included).
  const std::string text = to_text(scene);
  CHECK(text.find("\ninset bottom_right \"the unit square: H(u,v) = r'(u)(1-v) + s'(u)v\" \"u\" \"v\" {\n  quad quad ") !=
        std::string::npos);
  const Scene filtered = filter_scene(scene, {Role::Label, Role::Quad, Role::Boundary});
  REQUIRE(filtered.insets.size() == 1);
  CHECK(to_text(filtered).find(text.substr(text.find("\ninset "))) != std::string::npos);
}
