// "Predict the next step": the exercises of the viewer and of lesson beats. Before a step is
// shown the student guesses what it will do: where the advancing front's next point goes
// (next-point), which triangles form the Bowyer-Watson cavity of the next insertion (cavity), or
// which edge boundary recovery flips next (flip). This file finds the truth (the next step's
// typed events, read on the pipeline stepped once and sent back), picks the triangle or edge
// under a click, scores a guess, draws the question and the reveal into a Scene and writes the
// session's scores as CSV. GL-free: the viewer only collects clicks and shows what is drawn here.
//   next-point: score = max(0, 1 - d / h), d the distance from the guess to the accepted point,
//               h the ideal side s the front placed it with (EdgeTaken::size);
//   cavity:     score = |A ∩ B| / |A ∪ B| over the triangles (by their vertices) guessed and
//               destroyed (1 when both are empty);
//   flip:       1 for the edge flipped, 0 for any other.
#pragma once
#include "geometry/vec.hpp"
#include "scene/scene.hpp"
#include "stages/pipeline.hpp"
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace hymesh {

enum class ExerciseKind : std::uint8_t { NextPoint, Cavity, Flip };
const char* exercise_kind_name(ExerciseKind k);  // "next-point", "cavity", "flip"
std::optional<ExerciseKind> exercise_kind_from_name(std::string_view name);
const char* exercise_kind_names();  // "next-point, cavity, flip", for error messages
// What the student is asked, one sentence ("Click where the front's next point will go.").
const char* exercise_prompt(ExerciseKind k);

// A triangle or an edge of the triangulation, by its vertices (ascending) and where they are.
struct PickedTriangle {
  std::array<int, 3> v{-1, -1, -1};
  std::array<Vec2, 3> at{};
};
struct PickedEdge {
  std::array<int, 2> v{-1, -1};
  std::array<Vec2, 2> at{};
};

// What the step after the question does, and the hint the question shows (the front edge the
// step works on, the point to be inserted, the segment being recovered).
struct ExerciseTruth {
  ExerciseKind kind = ExerciseKind::NextPoint;
  std::uint64_t question_step = 0;  // the state the question is asked in; the answer is the next step
  // next-point: the point accepted, the ideal side h it was placed with, the front edge (hint)
  Vec2 point{0, 0};
  std::uint32_t point_index = 0;
  double h = 0;
  // cavity: the point inserted (hint) and the triangles its insertion destroyed
  std::vector<PickedTriangle> cavity;
  // flip: the edge removed and the one made; the segment being recovered (hint)
  PickedEdge removed, added;
  // the hint: the front edge (next-point), the segment (flip), both ends at the point (cavity)
  std::array<Vec2, 2> hint{};
  BBox focus;  // what the question frames: the hint (cavity: centred on the point, the size of its triangle)
};

struct ExerciseGuess {
  std::optional<Vec2> point;             // next-point
  std::vector<PickedTriangle> triangles; // cavity (toggled by clicks)
  std::optional<PickedEdge> edge;        // flip
  bool empty() const { return !point && triangles.empty() && !edge; }
};

struct ExerciseResult {
  double score = 0;     // 0..1
  std::string details;  // one line, e.g. "d = 0.0123 = 0.15 h (h = 0.08)"
};

// The truth of the step after the pipeline's current position, or nullopt when that step does
// not accept a point (insert a point destroying at least one triangle, flip an edge). The pipeline must record events (narrate);
// it is stepped once and sought back, so it is where it was on return.
std::optional<ExerciseTruth> next_step_truth(Pipeline& pipeline, ExerciseKind kind);
// The next question of this kind from the current position on: the step before the first step
// that has the kind's event, searched while the kind's stage (front, delaunay, recover) has not
// ended. The pipeline is sought back to where it was.
std::optional<std::uint64_t> find_next_question(Pipeline& pipeline, ExerciseKind kind);

// The finite triangle of the Bowyer-Watson triangulation containing p (nullopt: none, or the
// stage has no triangulation). The edge of that triangulation nearest p, within max_distance.
std::optional<PickedTriangle> pick_triangle(const PipelineState& state, Vec2 p);
std::optional<PickedEdge> pick_edge(const PipelineState& state, Vec2 p, double max_distance);

// The guess after a click at p: next-point puts the point there, cavity toggles the triangle
// under p, flip takes the edge nearest p (within max_distance, world units). False: nothing changed.
bool apply_click(const PipelineState& question_state, ExerciseKind kind, Vec2 p, double max_distance,
                 ExerciseGuess& guess);

double point_score(Vec2 guess, Vec2 truth, double h);
double set_overlap(const std::vector<std::array<int, 3>>& a, const std::vector<std::array<int, 3>>& b);
ExerciseResult score_exercise(const ExerciseTruth& truth, const ExerciseGuess& guess);
// One line on the truth ("point 812 at (1.23, 0.456), h = 0.08"), the lesson page's answer text.
std::string describe_truth(const ExerciseTruth& truth);

// The question: the drawing of the question's state without the last step's highlights (which
// would speak of the previous step: its cavity, its candidates), the hint (Role::Highlight),
// the guess so far (Role::Guess); the focus is the hint.
Scene exercise_question_scene(Scene drawn, const ExerciseTruth& truth, const ExerciseGuess* guess);
// The reveal: the drawing of the answer step, the truth (Role::Answer) and, when given, the
// guess beside it (Role::Guess) with its score as a label; the focus is the hint and the truth.
Scene exercise_answer_scene(Scene drawn, const ExerciseTruth& truth, const ExerciseGuess* guess,
                            const ExerciseResult* result);

// One scored exercise of a session; beat is from 1 (0: not in a lesson).
struct ExerciseRecord {
  std::string lesson;
  int beat = 0;
  ExerciseKind kind = ExerciseKind::NextPoint;
  std::uint64_t step = 0;  // the step revealed (the answer's global step)
  double score = 0;
  std::string details;
};
// "lesson,beat,kind,step,score,details" then one row per record, in order; the score with three
// decimals; fields with a comma, quote or line break quoted (RFC 4180).
std::string exercise_scores_csv(const std::vector<ExerciseRecord>& records);

}  // namespace hymesh
