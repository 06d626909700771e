// Boundary sampling (paper §3 step 1) and the stage pipeline: spacing follows h, ends are kept
// and corners stored once, and every path to a step gives a bit-identical state.
#include "io/domain_json.hpp"
#include "stages/pipeline.hpp"
#include "stages/sample_boundary.hpp"
#include <catch2/catch.hpp>
#include <random>

using namespace hymesh;

static const std::string kSrc = HYMESH_SOURCE_DIR;

TEST_CASE("sampling a segment with constant h gives equal spacing", "[sampling]") {
  DensityFunction h;
  h.terms.push_back(DensityTerm{});
  h.terms[0].h0 = 0.1;
  std::vector<double> t = sample_parameters(Segment{{0, 0}, {1, 0}}, h);
  REQUIRE(t.size() == 11);
  for (size_t i = 0; i < t.size(); ++i) CHECK(t[i] == Approx(i / 10.0).margin(1e-12));
}

TEST_CASE("spacing follows a varying h within 20 percent", "[sampling]") {
  DensityFunction h;
  DensityTerm d;
  d.kind = DensityTerm::Kind::Distance;
  d.h0 = 0.01, d.growth = 0.3, d.points = {{0, 0}};
  h.terms = {d};
  Curve arc = Arc{{1, 0}, {0, 1}, {0, 0}, true};
  Curve curves[] = {Segment{{0, 0}, {2, 0}}, arc, interpolate_bspline({{0, 0}, {0.5, 0.3}, {1, 0.2}, {2, 0.6}})};
  for (const Curve& c : curves) {
    std::vector<double> t = sample_parameters(c, h);
    REQUIRE(t.size() > 5);
    CHECK(t.front() == 0.0);
    CHECK(t.back() == 1.0);
    for (size_t i = 0; i + 1 < t.size(); ++i) {
      Vec2 a = evaluate(c, t[i]), b = evaluate(c, t[i + 1]);
      double len = arc_length(c, t[i], t[i + 1]);
      double hmid = h(evaluate(c, 0.5 * (t[i] + t[i + 1])));
      INFO(curve_type_name(c) << " piece " << i << " length " << len << " h " << hmid);
      CHECK(std::abs(len - hmid) <= 0.2 * hmid);
      CHECK(dist(a, b) <= len + 1e-12);
    }
  }
}

static std::shared_ptr<const Domain> shipped(const std::string& name) {
  return std::make_shared<Domain>(read_domain_file(kSrc + "/lessons/domains/" + name + ".json"));
}

TEST_CASE("sampling stage keeps curve ends once and closes every loop", "[sampling]") {
  Pipeline p(shipped("square-hole"));
  p.run_to_stage_end("sample");
  const auto& s = p.state().get<SampleState>().loops;
  REQUIRE(s.size() == 2);
  const LoopSamples& sq = s[0];
  int corners = 0;
  for (size_t i = 0; i < sq.points.size(); ++i) corners += sq.is_corner[i];
  CHECK(corners == 4);
  CHECK(sq.edge_curve.size() == sq.points.size());
  for (size_t i = 0; i < sq.points.size(); ++i)
    for (size_t j = i + 1; j < sq.points.size(); ++j) CHECK(dist(sq.points[i], sq.points[j]) > 1e-9);
  // The hole is one full circle: points on the circle, its start kept once.
  for (Vec2 q : s[1].points) CHECK(dist(q, {2, 2}) == Approx(1.0).epsilon(1e-12));
  CHECK(s[1].is_corner[0]);
  CHECK(std::count(s[1].is_corner.begin(), s[1].is_corner.end(), true) == 1);
}

TEST_CASE("airfoil sampling is denser at the leading and trailing edges", "[sampling]") {
  Pipeline p(shipped("naca0012"));
  p.run_to_end();
  const LoopSamples& af = p.state().get<SampleState>().loops[1];
  REQUIRE(af.points.size() > 100);
  double near_le = 1e9, mid = 0;
  for (size_t i = 0; i < af.points.size(); ++i) {
    double d = dist(af.points[i], af.points[(i + 1) % af.points.size()]);
    Vec2 m = 0.5 * (af.points[i] + af.points[(i + 1) % af.points.size()]);
    if (m.x < 0.01) near_le = std::min(near_le, d);
    if (std::abs(m.x - 0.5) < 0.05) mid = std::max(mid, d);
  }
  CHECK(near_le < 0.25 * mid);
}

TEST_CASE("stepping, seeking at random and running in one go give identical states", "[pipeline]") {
  for (const char* name : {"square-hole", "annulus", "naca0012", "binaca0012", "e211"}) {
    INFO(name);
    auto d = shipped(name);
    Pipeline once(d, PipelineOptions{false});
    std::uint64_t total = once.run_to_end();
    REQUIRE(total > 10);
    std::string final_print = fingerprint(once.state());

    Pipeline stepped(d);
    while (stepped.step()) {}
    CHECK(fingerprint(stepped.state()) == final_print);

    Pipeline seeking(d);
    std::mt19937_64 rng(42);
    for (int k = 0; k < 40; ++k) {
      std::uint64_t n = rng() % (total + 1);
      seeking.seek(n);
      REQUIRE(seeking.step_count() == n);
      Pipeline reference(d);
      reference.seek(n);
      CHECK(fingerprint(seeking.state()) == fingerprint(reference.state()));
      CHECK(seeking.narration() == reference.narration());
    }
    seeking.seek(total);
    CHECK(fingerprint(seeking.state()) == final_print);
    seeking.back(3);
    CHECK(seeking.step_count() == total - 3);
  }
}

// The checkpoints' count and memory are both bounded (at most 65, within their budget, a share of
// the largest live state); seeking replays at most the longest gap between two checkpoints.
TEST_CASE("checkpoints stay bounded and seeking back in a 100 000-step run is cheap", "[pipeline]") {
  nlohmann::json doc = read_json_file(kSrc + "/lessons/domains/square-hole.json");
  doc["density"] = {{"type", "constant"}, {"h", 0.02}};
  auto d = std::make_shared<Domain>(parse_domain(doc, "fine-square-hole.json", "."));
  Pipeline p(d);
  std::uint64_t total = p.run_to_end();
  REQUIRE(total > 100000);
  CHECK(p.checkpoint_count() <= 65);
  CHECK(p.checkpoint_count() >= 2);
  CHECK(p.checkpoint_bytes() <= p.checkpoint_budget());
  std::string end_print = fingerprint(p.state());
  for (std::uint64_t target : {total / 2, total / 7, total - 1000, std::uint64_t(12345)}) {
    p.seek(target);
    CHECK(p.step_count() == target);
    // Replayed from a checkpoint: at most the longest gap between two, here under half the run.
    CHECK(p.last_seek_replayed() <= total / 2);
  }
  p.seek(total);
  CHECK(fingerprint(p.state()) == end_print);
}

TEST_CASE("a loop whose last curve has no point of its own places no point twice", "[sampling]") {
  // A square hole smaller than h: every side is one segment, and the last side's two ends are
  // both placed already (regression: random domain seed 51 placed the first corner twice).
  nlohmann::json doc = nlohmann::json::parse(R"({
    "loops": [
      {"name": "outer", "kind": "outer", "curves": [{"type": "circle", "center": [0, 0], "radius": 1}]},
      {"name": "hole", "kind": "hole", "curves": [
        {"type": "segment", "from": [0, 0], "to": [0, 0.05]},
        {"type": "segment", "from": [0, 0.05], "to": [0.05, 0.05]},
        {"type": "segment", "from": [0.05, 0.05], "to": [0.05, 0]},
        {"type": "segment", "from": [0.05, 0], "to": [0, 0]}]}],
    "density": {"h": 0.2}})");
  auto d = std::make_shared<Domain>(parse_domain(doc, "tiny-hole.json", "."));
  Pipeline p(d, PipelineOptions{false});
  p.run_to_stage_end("sample");
  const LoopSamples& hole = p.state().get<SampleState>().loops[1];
  CHECK(hole.points.size() == 4);
  CHECK(hole.edge_curve == std::vector<int>{0, 1, 2, 3});
  p.run_to_end();
  CHECK_FALSE(p.failed());
}
