// The session's "run until the next event", the timeline's event marks and the inspector on
// in-progress state (session_events.cpp, inspector.hpp step_items): run_until lands where the
// core's run_until does and stays put (saying so) when there is none; the marks are exactly the
// steps run_until visits, with the stage boundaries of a full run; mid-Delaunay the inspector
// names the point being inserted and the triangle it lies in with the narration's indices, and a
// pin near that point or inside that triangle finds them (before this, "in no element yet").
#include "stages/pipeline.hpp"
#include "stages/run_until.hpp"
#include "stages/delaunay_stage.hpp"
#include "io/domain_json.hpp"
#include "viewer/session/session.hpp"

#include <catch2/catch.hpp>

#include <fmt/format.h>

using namespace hymesh;
using hymesh::viewer::Session;
using hymesh::viewer::StepItem;

namespace {
const std::string kSrc = HYMESH_SOURCE_DIR;
const std::string kSquare = kSrc + "/lessons/domains/square-hole.json";
const std::string kNaca = kSrc + "/lessons/domains/naca0012.json";
}  // namespace

TEST_CASE("run until in the session: found as the core finds it, not found stays put", "[session][until]") {
  Session s;
  s.open(kSquare);
  REQUIRE(s.loaded());
  Pipeline ref(std::make_shared<Domain>(read_domain_file(kSquare)));
  const RunUntilResult r = run_until(ref, {UntilKind::Rejection, {}});
  REQUIRE(r.found);
  CHECK(s.run_until({UntilKind::Rejection, {}}));
  CHECK(s.step() == r.at);
  CHECK(s.status() == fmt::format("next rejected candidate: step {}", r.at));
  CHECK(s.narration().front().step == r.at);
  const std::uint64_t here = s.step();
  CHECK_FALSE(s.run_until({UntilKind::Flip, {}}));  // square-hole has no recovery flip
  CHECK(s.step() == here);
  CHECK(s.status().rfind(fmt::format("no recovery flip after step {} (the pipeline ends at step ", here), 0) == 0);
}

TEST_CASE("the timeline's marks are the steps run until visits, and the stages of a full run", "[session][until]") {
  Session s;
  s.open(kSquare);
  const Session::EventMarks& m = s.event_marks({UntilKind::Rejection, {}});
  CHECK(m.complete);
  REQUIRE(m.count > 1);
  CHECK(m.steps.size() == std::min<std::size_t>(m.count, Session::kMaxMarks));
  Pipeline ref(std::make_shared<Domain>(read_domain_file(kSquare)));
  std::vector<std::uint64_t> visited;
  for (RunUntilResult r; (r = run_until(ref, {UntilKind::Rejection, {}})).found;) visited.push_back(r.at);
  visited.resize(std::min<std::size_t>(visited.size(), Session::kMaxMarks));
  CHECK(m.steps == visited);
  CHECK(m.scanned_to == ref.step_count());
  REQUIRE(m.stages.size() == ref.stages().size());
  for (std::size_t i = 0; i < m.stages.size(); ++i) CHECK(m.stages[i].first_step == ref.stages()[i].first_step);
  // Cached per pipeline and kind: the same object; another kind is scanned anew.
  CHECK(&s.event_marks({UntilKind::Rejection, {}}) == &m);
  CHECK(s.event_marks({UntilKind::Stage, "smooth"}).count == ref.stages().back().steps);
}

TEST_CASE("mid-Delaunay the inspector shows the point and its triangle, and a pin finds them", "[session][inspector]") {
  Session s;
  s.open(kNaca);
  s.run_to_stage("delaunay");
  s.step_forward(2000);
  const Pipeline& p = *s.pipeline();
  REQUIRE(p.stages()[size_t(p.state().last_step_stage)].name == "delaunay");
  const auto* located = find_event<event::Located>(p.events());
  REQUIRE(located);
  REQUIRE(located->triangle[2] >= 0);
  const std::string point = fmt::format("point {} (", located->point);
  const std::string triangle = fmt::format("triangle ({}, {}, {})", located->triangle[0], located->triangle[1], located->triangle[2]);
  // The narration names them so.
  CHECK(p.narration().find(fmt::format("point {} (", located->point)) == 0);
  CHECK(p.narration().find("in " + triangle) != std::string::npos);
  const std::vector<StepItem> items = s.step_items();
  REQUIRE(items.size() >= 2);
  CHECK(items[0].label.rfind(point, 0) == 0);
  CHECK(items[0].kind == StepItem::Kind::Point);
  CHECK(items[1].label.rfind(triangle, 0) == 0);
  REQUIRE(items[1].at.size() == 3);
  const auto& tri = p.state().get<TriangulationState>().triangulation.points();
  CHECK(items[1].at[0] == tri[size_t(located->triangle[0])]);

  // The assembled mesh has no element yet; a click near the point pins the point.
  const double tol = 0.01;
  s.pin(located->at + Vec2{0.3 * tol, 0}, tol);
  CHECK_FALSE(s.pinned_element());
  auto pinned = s.pinned_step_item();
  REQUIRE(pinned);
  CHECK(pinned->label.rfind(point, 0) == 0);
  CHECK(s.summary().find("on " + point) != std::string::npos);
  // Inside the triangle, away from the point: the triangle.
  const Vec2 c = (items[1].at[0] + items[1].at[1] + items[1].at[2]) / 3.0;
  const Vec2 inside = c + 0.5 * (items[1].at[0] - c);
  s.pin(inside, 1e-9);
  pinned = s.pinned_step_item();
  REQUIRE(pinned);
  CHECK(pinned->label.rfind(triangle, 0) == 0);
  // Far away: nothing.
  s.pin(Vec2{1e6, 1e6}, tol);
  CHECK_FALSE(s.pinned_step_item());
}

TEST_CASE("in the front stage the inspector shows the front edge and the candidates", "[session][inspector]") {
  Session s;
  s.open(kSquare);
  REQUIRE(s.run_until({UntilKind::Rejection, {}}));
  const std::vector<StepItem> items = s.step_items();
  const auto* edge = find_event<event::EdgeTaken>(s.pipeline()->events());
  REQUIRE(edge);
  REQUIRE_FALSE(items.empty());
  CHECK(items[0].label == fmt::format("front edge {} ({}-{})", edge->id, edge->a, edge->b));
  CHECK(items[0].kind == StepItem::Kind::Edge);
  bool rejected = false;
  for (const StepItem& i : items) rejected |= i.label.find("candidate (") == 0 && i.label.find(": rejected, ") != std::string::npos;
  CHECK(rejected);
  // A pin on the middle of the edge finds the edge.
  s.pin((items[0].at[0] + items[0].at[1]) / 2.0, 1e-6);
  auto pinned = s.pinned_step_item();
  REQUIRE(pinned);
  CHECK(pinned->label == items[0].label);
}
