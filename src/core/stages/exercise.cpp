// Predict-the-next-step exercises (see exercise.hpp): the truth read from the next step's typed
// events, picking under a click, the scores, the question and reveal drawings and the CSV of a
// session's scores. No paper equation: the teaching layer over the stages' events.
#include "stages/exercise.hpp"
#include "geometry/predicates.hpp"
#include "io/scene_filter.hpp"
#include "stages/delaunay_stage.hpp"
#include "stages/front_stage.hpp"
#include "stages/recovery_stage.hpp"
#include <algorithm>
#include <cmath>
#include <set>

namespace hymesh {

const char* exercise_kind_name(ExerciseKind k) {
  switch (k) {
    case ExerciseKind::NextPoint: return "next-point";
    case ExerciseKind::Cavity: return "cavity";
    case ExerciseKind::Flip: return "flip";
  }
  return "unknown";
}

std::optional<ExerciseKind> exercise_kind_from_name(std::string_view name) {
  for (ExerciseKind k : {ExerciseKind::NextPoint, ExerciseKind::Cavity, ExerciseKind::Flip})
    if (name == exercise_kind_name(k)) return k;
  return std::nullopt;
}

const char* exercise_kind_names() { return "next-point, cavity, flip"; }

const char* exercise_prompt(ExerciseKind k) {
  switch (k) {
    case ExerciseKind::NextPoint: return "Click where the front's next point will go (the edge it works on is marked).";
    case ExerciseKind::Cavity: return "Click the triangles whose circumcircle holds the marked point: its cavity (a click toggles).";
    case ExerciseKind::Flip: return "Click the edge that recovery flips next (the missing segment is marked).";
  }
  return "";
}

namespace {

const char* stage_of(ExerciseKind k) {
  switch (k) {
    case ExerciseKind::NextPoint: return "front";
    case ExerciseKind::Cavity: return "delaunay";
    case ExerciseKind::Flip: return "recover";
  }
  return "";
}

bool has_answer_event(const std::vector<StepEvent>& events, ExerciseKind k) {
  switch (k) {
    case ExerciseKind::NextPoint: return find_event<event::PointAccepted>(events) != nullptr;
    case ExerciseKind::Cavity: {  // the first insertions (into nothing yet) destroy no triangle: no question
      const auto* c = find_event<event::CavityFound>(events);
      return c && c->triangles > 0;
    }
    case ExerciseKind::Flip: return find_event<event::EdgeFlipped>(events) != nullptr;
  }
  return false;
}

PickedTriangle picked(std::array<int, 3> v, const std::vector<Vec2>& pts) {
  std::sort(v.begin(), v.end());
  PickedTriangle t;
  t.v = v;
  for (int k = 0; k < 3; ++k) t.at[size_t(k)] = pts[size_t(v[size_t(k)])];
  return t;
}

PickedEdge picked(std::array<int, 2> v, const std::vector<Vec2>& pts) {
  if (v[0] > v[1]) std::swap(v[0], v[1]);
  return {v, {pts[size_t(v[0])], pts[size_t(v[1])]}};
}

// The Bowyer-Watson triangulation of a state, when it has one with triangles.
const Triangulation* triangulation_of(const PipelineState& state) {
  const TriangulationState* t = state.find<TriangulationState>();
  if (!t || t->delaunay_front || t->triangulation.raw_triangles().empty()) return nullptr;
  return &t->triangulation;
}

std::vector<std::array<int, 3>> vertex_sets(const std::vector<PickedTriangle>& ts) {
  std::vector<std::array<int, 3>> out;
  for (const PickedTriangle& t : ts) out.push_back(t.v);
  return out;
}

}  // namespace

std::optional<ExerciseTruth> next_step_truth(Pipeline& pipeline, ExerciseKind kind) {
  const std::uint64_t at = pipeline.step_count();
  if (pipeline.finished() || !pipeline.state().recording()) return std::nullopt;
  pipeline.step();
  const PipelineState& s = pipeline.state();
  std::optional<ExerciseTruth> out;
  if (has_answer_event(s.events, kind)) {
    ExerciseTruth t;
    t.kind = kind;
    t.question_step = at;
    if (kind == ExerciseKind::NextPoint) {
      const auto* a = find_event<event::PointAccepted>(s.events);
      const auto* e = find_event<event::EdgeTaken>(s.events);
      const auto& pts = s.get<FrontState>().front->points();
      t.point = a->at;
      t.point_index = a->point;
      t.h = e->size > 0 ? e->size : e->length;
      t.hint = {pts[e->a], pts[e->b]};
      t.focus.add(t.hint[0]), t.focus.add(t.hint[1]);
    } else if (kind == ExerciseKind::Cavity) {
      const TriangulationState& ts = s.get<TriangulationState>();
      const auto& pts = ts.triangulation.points();
      const auto* located = find_event<event::Located>(s.events);
      for (const auto& c : ts.last_insert.cavity)
        if (c[0] >= 0 && c[1] >= 0 && c[2] >= 0) t.cavity.push_back(picked(c, pts));
      std::sort(t.cavity.begin(), t.cavity.end(), [](const PickedTriangle& x, const PickedTriangle& y) { return x.v < y.v; });
      t.hint = {located->at, located->at};
      // Centred on the point (it is in the view's centre, and so is a triangle of its cavity: the
      // one it lies in), as large as the triangle it lies in.
      BBox tri;
      for (int v : located->triangle)
        if (v >= 0) tri.add(pts[size_t(v)]);
      const double r = std::max({tri.size().x, tri.size().y, 1e-12});
      t.focus.add(located->at - Vec2{r, r});
      t.focus.add(located->at + Vec2{r, r});
    } else {
      const auto* f = find_event<event::EdgeFlipped>(s.events);
      const auto& pts = s.get<TriangulationState>().triangulation.points();
      const auto& seg = s.get<RecoveryState>().segments[f->segment];
      t.removed = picked(f->removed, pts);
      t.added = picked(f->added, pts);
      t.hint = {pts[size_t(seg[0])], pts[size_t(seg[1])]};
      t.focus.add(t.hint[0]), t.focus.add(t.hint[1]);
    }
    out = std::move(t);
  }
  pipeline.seek(at);
  return out;
}

std::optional<std::uint64_t> find_next_question(Pipeline& pipeline, ExerciseKind kind) {
  const std::uint64_t start = pipeline.step_count();
  if (!pipeline.state().recording()) return std::nullopt;
  int stage = -1;
  for (size_t i = 0; i < pipeline.stages().size(); ++i)
    if (pipeline.stages()[i].name == stage_of(kind)) stage = int(i);
  std::optional<std::uint64_t> found;
  while (stage >= 0 && !pipeline.finished() && pipeline.current_stage_index() <= stage) {
    const std::uint64_t before = pipeline.step_count();
    pipeline.step();
    if (pipeline.state().last_step_stage == stage && has_answer_event(pipeline.events(), kind)) {
      found = before;
      break;
    }
  }
  pipeline.seek(start);
  return found;
}

std::optional<PickedTriangle> pick_triangle(const PipelineState& state, Vec2 p) {
  const Triangulation* t = triangulation_of(state);
  if (!t) return std::nullopt;
  const auto& pts = t->points();
  for (const Tri& tri : t->raw_triangles()) {
    if (tri.is_ghost()) continue;
    const Vec2 a = pts[size_t(tri.v[0])], b = pts[size_t(tri.v[1])], c = pts[size_t(tri.v[2])];
    if (orient2d(a, b, p) >= 0 && orient2d(b, c, p) >= 0 && orient2d(c, a, p) >= 0) return picked(tri.v, pts);
  }
  return std::nullopt;
}

std::optional<PickedEdge> pick_edge(const PipelineState& state, Vec2 p, double max_distance) {
  const Triangulation* t = triangulation_of(state);
  if (!t) return std::nullopt;
  const auto& pts = t->points();
  std::optional<PickedEdge> best;
  double best_d = max_distance;
  for (const Tri& tri : t->raw_triangles()) {
    if (tri.is_ghost()) continue;
    for (int k = 0; k < 3; ++k) {
      const int a = tri.v[size_t(k)], b = tri.v[size_t((k + 1) % 3)];
      if (a > b) continue;  // each interior edge once (its other side has it as b -> a)
      const double d = point_segment_distance(p, pts[size_t(a)], pts[size_t(b)]);
      if (d < best_d || (d == best_d && !best)) best_d = d, best = picked(std::array<int, 2>{a, b}, pts);
    }
  }
  // Hull edges run a -> b with a > b in their only finite triangle.
  for (const Tri& tri : t->raw_triangles()) {
    if (!tri.is_ghost()) continue;
    const int a = tri.v[0], b = tri.v[1];
    const double d = point_segment_distance(p, pts[size_t(a)], pts[size_t(b)]);
    if (d < best_d) best_d = d, best = picked(std::array<int, 2>{a, b}, pts);
  }
  return best;
}

bool apply_click(const PipelineState& question_state, ExerciseKind kind, Vec2 p, double max_distance,
                 ExerciseGuess& guess) {
  switch (kind) {
    case ExerciseKind::NextPoint: guess.point = p; return true;
    case ExerciseKind::Cavity: {
      const std::optional<PickedTriangle> t = pick_triangle(question_state, p);
      if (!t) return false;
      auto same = std::find_if(guess.triangles.begin(), guess.triangles.end(), [&](const PickedTriangle& g) { return g.v == t->v; });
      if (same != guess.triangles.end()) guess.triangles.erase(same);
      else guess.triangles.push_back(*t);
      return true;
    }
    case ExerciseKind::Flip: {
      const std::optional<PickedEdge> e = pick_edge(question_state, p, max_distance);
      if (!e) return false;
      guess.edge = e;
      return true;
    }
  }
  return false;
}

double point_score(Vec2 guess, Vec2 truth, double h) {
  if (!(h > 0)) return guess == truth ? 1.0 : 0.0;
  return std::max(0.0, 1.0 - dist(guess, truth) / h);
}

double set_overlap(const std::vector<std::array<int, 3>>& a, const std::vector<std::array<int, 3>>& b) {
  const std::set<std::array<int, 3>> sa(a.begin(), a.end()), sb(b.begin(), b.end());
  std::size_t common = 0;
  for (const auto& t : sa) common += sb.count(t);
  const std::size_t all = sa.size() + sb.size() - common;
  return all == 0 ? 1.0 : double(common) / double(all);
}

ExerciseResult score_exercise(const ExerciseTruth& truth, const ExerciseGuess& guess) {
  ExerciseResult r;
  switch (truth.kind) {
    case ExerciseKind::NextPoint:
      if (!guess.point) return {0, narrate("no guess; point {} at ({:.6g}, {:.6g})", truth.point_index, truth.point.x, truth.point.y)};
      r.score = point_score(*guess.point, truth.point, truth.h);
      r.details = narrate("guess ({:.6g}, {:.6g}), point {} at ({:.6g}, {:.6g}): d = {:.4g} = {:.2f} h (h = {:.4g})",
                          guess.point->x, guess.point->y, truth.point_index, truth.point.x, truth.point.y,
                          dist(*guess.point, truth.point), dist(*guess.point, truth.point) / truth.h, truth.h);
      return r;
    case ExerciseKind::Cavity: {
      const auto g = vertex_sets(guess.triangles), t = vertex_sets(truth.cavity);
      r.score = set_overlap(g, t);
      const std::set<std::array<int, 3>> sg(g.begin(), g.end()), st(t.begin(), t.end());
      std::size_t common = 0;
      for (const auto& x : sg) common += st.count(x);
      r.details = narrate("{} of the {} cavity triangles found, {} missed, {} extra", common, st.size(), st.size() - common,
                          sg.size() - common);
      return r;
    }
    case ExerciseKind::Flip:
      r.score = guess.edge && guess.edge->v == truth.removed.v ? 1.0 : 0.0;
      r.details = guess.edge ? narrate("guessed edge {}-{}, flipped {}-{} to {}-{}: {}", guess.edge->v[0], guess.edge->v[1],
                                       truth.removed.v[0], truth.removed.v[1], truth.added.v[0], truth.added.v[1],
                                       r.score > 0 ? "right" : "wrong")
                             : narrate("no guess; flipped {}-{} to {}-{}", truth.removed.v[0], truth.removed.v[1],
                                       truth.added.v[0], truth.added.v[1]);
      return r;
  }
  return r;
}

std::string describe_truth(const ExerciseTruth& truth) {
  switch (truth.kind) {
    case ExerciseKind::NextPoint:
      return narrate("The front accepts point {} at ({:.4g}, {:.4g}), the apex on the marked edge for the ideal side "
                     "h = {:.4g}; the circle of radius h around it is where a guess scores above 0.",
                     truth.point_index, truth.point.x, truth.point.y, truth.h);
    case ExerciseKind::Cavity:
      return narrate("The cavity is {} triangle{}: those whose circumcircle holds the point (outlined); they are replaced "
                     "by the fan from the point.",
                     truth.cavity.size(), truth.cavity.size() == 1 ? "" : "s");
    case ExerciseKind::Flip:
      return narrate("Recovery flips edge {}-{} (outlined) to {}-{}.", truth.removed.v[0], truth.removed.v[1],
                     truth.added.v[0], truth.added.v[1]);
  }
  return {};
}

namespace {

std::set<Role> last_step_roles(ExerciseKind k) {
  switch (k) {
    case ExerciseKind::NextPoint:
      return {Role::ActiveEdge, Role::Candidate, Role::Rejected, Role::NewPoint, Role::ProximityCircle};
    case ExerciseKind::Cavity:
      return {Role::Cavity, Role::NewTriangle, Role::Circumcircle, Role::NewPoint, Role::Located};
    case ExerciseKind::Flip: return {Role::NewTriangle};
  }
  return {};
}

void add_hint(Scene& s, const ExerciseTruth& t) {
  if (t.kind == ExerciseKind::Cavity) s.points.push_back({t.hint[0], Role::Highlight});
  else s.segments.push_back({t.hint[0], t.hint[1], Role::Highlight});
}

void add_guess(Scene& s, const ExerciseGuess& g) {
  for (const PickedTriangle& t : g.triangles) s.triangles.push_back({t.at, Role::Guess});
  if (g.edge) s.segments.push_back({g.edge->at[0], g.edge->at[1], Role::Guess});
  if (g.point) s.points.push_back({*g.point, Role::Guess});
}

}  // namespace

Scene exercise_question_scene(Scene drawn, const ExerciseTruth& truth, const ExerciseGuess* guess) {
  Scene s = filter_scene(drawn, last_step_roles(truth.kind));
  add_hint(s, truth);
  if (guess) add_guess(s, *guess);
  s.focus = truth.focus;
  return s;
}

Scene exercise_answer_scene(Scene drawn, const ExerciseTruth& truth, const ExerciseGuess* guess,
                            const ExerciseResult* result) {
  Scene s = std::move(drawn);
  add_hint(s, truth);
  if (guess) add_guess(s, *guess);
  Vec2 label_at = truth.hint[0];
  switch (truth.kind) {
    case ExerciseKind::NextPoint:
      s.circles.push_back({truth.point, truth.h, Role::Answer});
      s.points.push_back({truth.point, Role::Answer});
      if (guess && guess->point) s.segments.push_back({*guess->point, truth.point, Role::Guess});
      label_at = guess && guess->point ? *guess->point : truth.point;
      break;
    case ExerciseKind::Cavity:
      for (const PickedTriangle& t : truth.cavity)
        for (int k = 0; k < 3; ++k) s.segments.push_back({t.at[size_t(k)], t.at[size_t((k + 1) % 3)], Role::Answer});
      break;
    case ExerciseKind::Flip:
      s.segments.push_back({truth.removed.at[0], truth.removed.at[1], Role::Answer});
      if (guess && guess->edge) label_at = 0.5 * (guess->edge->at[0] + guess->edge->at[1]);
      break;
  }
  // The score below what it speaks of, not over the guess and the truth.
  if (truth.kind == ExerciseKind::NextPoint) {
    label_at = truth.point - Vec2{0, 1.25 * truth.h};
  } else if (truth.kind == ExerciseKind::Cavity) {
    BBox b;
    for (const PickedTriangle& t : truth.cavity)
      for (Vec2 v : t.at) b.add(v);
    if (guess)
      for (const PickedTriangle& t : guess->triangles)
        for (Vec2 v : t.at) b.add(v);
    if (!b.empty()) label_at = Vec2{0.5 * (b.lo.x + b.hi.x), b.lo.y - 0.25 * std::max(b.size().x, b.size().y)};
  }
  if (result) s.labels.push_back({label_at, narrate("score {:.2f}", result->score), Role::Guess});
  s.focus = truth.focus;
  if (truth.kind == ExerciseKind::NextPoint) s.focus.add(truth.point);
  for (const PickedTriangle& t : truth.cavity)
    for (Vec2 v : t.at) s.focus.add(v);
  if (guess && guess->point) s.focus.add(*guess->point);
  return s;
}

namespace {

std::string csv_field(const std::string& f) {
  if (f.find_first_of(",\"\r\n") == std::string::npos) return f;
  std::string out = "\"";
  for (char c : f) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

}  // namespace

std::string exercise_scores_csv(const std::vector<ExerciseRecord>& records) {
  std::string out = "lesson,beat,kind,step,score,details\n";
  for (const ExerciseRecord& r : records)
    out += csv_field(r.lesson) + "," + (r.beat > 0 ? std::to_string(r.beat) : std::string()) + "," +
           exercise_kind_name(r.kind) + "," + std::to_string(r.step) + "," + narrate("{:.3f}", r.score) + "," +
           csv_field(r.details) + "\n";
  return out;
}

}  // namespace hymesh
