// The compare figure (scene/compare_figure.hpp) and the second pipeline's overrides and positions
// (io/compare_run.hpp): the difference view marks exactly the elements one Scene has and the
// other has not, the panels share one world box, and a position maps into each pipeline.
#include "io/compare_run.hpp"
#include "io/domain_json.hpp"
#include "io/input_error.hpp"
#include "scene/compare_figure.hpp"
#include "stages/assemble.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <set>

using namespace hymesh;

namespace {

std::size_t highlighted(const Scene& s) {
  std::size_t n = 0;
  for (const SceneTriangle& t : s.triangles) n += t.role == Role::Highlight;
  for (const SceneQuad& q : s.quads) n += q.role == Role::Highlight;
  return n;
}

std::shared_ptr<const Domain> square_hole(const std::vector<std::string>& sets = {}) {
  const std::string path = std::string(HYMESH_SOURCE_DIR) + "/lessons/domains/square-hole.json";
  nlohmann::json doc = read_json_file(path);
  for (const std::string& s : sets) apply_override(doc, s, path);
  return std::make_shared<Domain>(parse_domain(doc, path, std::string(HYMESH_SOURCE_DIR) + "/lessons/domains"));
}

// The elements of a mesh as sets of corner coordinates.
std::set<std::vector<double>> element_set(const HybridMesh& m) {
  std::set<std::vector<double>> out;
  for (const auto& t : m.triangles) {
    std::vector<Vec2> v;
    for (auto i : t) v.push_back(m.nodes[size_t(i)]);
    std::sort(v.begin(), v.end(), [](Vec2 p, Vec2 q) { return p.x < q.x || (p.x == q.x && p.y < q.y); });
    std::vector<double> key;
    for (Vec2 p : v) key.push_back(p.x), key.push_back(p.y);
    out.insert(key);
  }
  return out;
}

}  // namespace

TEST_CASE("the difference view marks exactly the elements in one scene only", "[compare]") {
  SceneBuilder a, b;
  const Vec2 p0{0, 0}, p1{1, 0}, p2{0, 1}, p3{1, 1}, p4{2, 0}, p5{2, 1};
  a.triangle(p0, p1, p2, Role::Triangle);   // in both (B lists its corners in another order)
  a.triangle(p1, p3, p2, Role::Cavity);     // in both, another role in B
  a.triangle(p1, p4, p3, Role::Triangle);   // A only
  a.quad(p1, p4, p5, p3, Role::Quad);       // in both
  a.triangle(p0, p4, p5, Role::Highlight);  // not an element
  b.triangle(p2, p0, p1, Role::Triangle);
  b.triangle(p1, p3, p2, Role::NewTriangle);
  b.triangle(p4, p5, p3, Role::Triangle);   // B only
  b.quad(p3, p1, p4, p5, Role::QualityGood);
  b.quad(p0, p1, p3, p2, Role::Quad);       // B only
  const Scene sa = std::move(a).build(), sb = std::move(b).build();
  const ElementDifference d = element_difference(sa, sb);
  CHECK(d.triangles_only_a == std::vector<std::size_t>{2});
  CHECK(d.quads_only_a.empty());
  CHECK(d.triangles_only_b == std::vector<std::size_t>{2});
  CHECK(d.quads_only_b == std::vector<std::size_t>{1});

  CompareFigureInput in;
  in.a.scene = sa;
  in.a.label = "x=1";
  in.b.scene = sb;
  in.b.label = "x=2";
  const CompareFigure f = compare_figure(in, 800, 600);
  REQUIRE(f.scene.insets.size() == 2);
  const Scene& pa = f.scene.insets[0].content;
  const Scene& pb = f.scene.insets[1].content;
  CHECK(highlighted(pa) == 2);  // the one of A's own plus the marked triangle
  CHECK(highlighted(pb) == 2);
  CHECK(pa.triangles.back().v == sa.triangles[2].v);
  CHECK(pb.quads.back().v == sb.quads[1].v);
  // One world box for both panels: the union of the two scenes' bounds.
  BBox both = sa.bounds();
  both.add(sb.bounds());
  CHECK(f.scene.insets[0].view.lo == both.lo);
  CHECK(f.scene.insets[1].view.hi == both.hi);
  CHECK(f.scene.insets[0].caption.find("1 in A only") != std::string::npos);
  CHECK(f.scene.insets[1].caption.find("2 in B only") != std::string::npos);
  // Without the difference view nothing is marked.
  in.difference = false;
  CHECK(highlighted(compare_figure(in, 800, 600).scene.insets[0].content) == 1);
}

TEST_CASE("the difference of two meshes of a small domain is their elements' set difference", "[compare]") {
  // Two densities of the square with a hole, finished: the scenes' difference must be the set
  // difference of the assembled meshes' triangles.
  Pipeline a(square_hole(), PipelineOptions{false}), b(square_hole({"density.h0=0.3"}), PipelineOptions{false});
  a.run_to_end();
  b.run_to_end();
  const ElementDifference d = element_difference(a.draw(), b.draw());
  const auto ea = element_set(assemble_mesh(a.state())), eb = element_set(assemble_mesh(b.state()));
  std::size_t only_a = 0, only_b = 0;
  for (const auto& k : ea) only_a += !eb.count(k);
  for (const auto& k : eb) only_b += !ea.count(k);
  CHECK(only_a > 0);
  CHECK(d.only_a() == only_a);
  CHECK(d.only_b() == only_b);
  // The same pipeline twice: nothing differs.
  CHECK(element_difference(a.draw(), a.draw()).only_a() == 0);
}

TEST_CASE("compare overrides: options, aliases, JSON paths and bad ones", "[compare]") {
  CHECK(parse_compare_override("triangulator=lo", "--compare").value == "delaunay-front");
  CHECK(parse_compare_override("triangulator=lo", "--compare").option);
  CHECK(parse_compare_override("smoothing-sweeps=0", "--compare").path == "smoothing_sweeps");
  CHECK(!parse_compare_override("zones[0].layers=4", "--compare").option);
  CHECK_THROWS_AS(parse_compare_override("triangulator=fast", "--compare"), InputError);
  CHECK_THROWS_AS(parse_compare_override("smoothing_sweeps=-1", "--compare"), InputError);
  CHECK_THROWS_AS(parse_compare_override("novalue", "--compare"), InputError);
  CHECK_THROWS_AS(parse_compare_override("=3", "--compare"), InputError);
  const std::vector<CompareOverride> o = {parse_compare_override("triangulator=lo", "c"),
                                          parse_compare_override("density.h=0.3", "c")};
  CHECK(compare_options(PipelineOptions{}, o).triangulator == PipelineOptions::Triangulator::DelaunayFront);
  CHECK(compare_domain_sets(o) == std::vector<std::string>{"density.h=0.3"});
  const nlohmann::json doc = nlohmann::json::parse(R"({"density": {"h": 0.1}})");
  CHECK(compare_label_a(doc, PipelineOptions{}, o) == "triangulator=bowyer-watson, density.h=0.1");
  CHECK(compare_label_b(o) == "triangulator=delaunay-front, density.h=0.3");
}

TEST_CASE("a stage position maps to the same stage position in each pipeline, clamped", "[compare]") {
  Pipeline a(square_hole(), PipelineOptions{false}), b(square_hole({"density.h0=0.3"}), PipelineOptions{false});
  a.run_to_end();
  b.run_to_end();
  const StageInfo& fa = a.stages()[2];  // front
  const StageInfo& fb = b.stages()[2];
  REQUIRE(fa.name == "front");
  REQUIRE(fa.steps > fb.steps);
  const StagePosition mid{std::string("front"), fb.steps + 1, false};
  CHECK(compare_step(mid, a, "--at") == fa.first_step + fb.steps + 1);
  CHECK(compare_step(mid, b, "--at") == fb.first_step + fb.steps);  // clamped to B's end of the stage
  CHECK(compare_step(StagePosition{std::nullopt, 1u << 30, false}, b, "--at") == b.step_count());
  CHECK(compare_step(StagePosition{std::nullopt, 0, true}, a, "--at") == a.step_count());
}
