// The viewer's session: everything hymesh-view knows apart from the window. It holds the domain
// document (path, the JSON as read, a lesson's overrides and the Parameters panel's own), the
// Pipeline built from it, the lesson and its beats' global steps, the stepping and play clock,
// the narration of the last steps, the mesh inspector of the current step with the highlighted
// histogram bar and the pinned point, and the errors, warnings and status line. A bad file or
// value leaves the last good state in place and sets error(). No GL, GLFW or ImGui: the panels
// read and command it, and unit tests drive it without a window. Presentation only; no paper
// equation.
#pragma once
#include "io/compare_run.hpp"
#include "io/lesson.hpp"
#include "stages/pipeline.hpp"
#include "stages/run_until.hpp"
#include "stages/exercise.hpp"
#include "viewer/session/inspector.hpp"
#include "viewer/session/parameters.hpp"

#include <nlohmann/json.hpp>

#include <atomic>
#include <cstdint>
#include <deque>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

namespace hymesh::viewer {

struct NarrationLine {
  std::uint64_t step;
  std::string text;
};

// Where the pipeline stands, as the timeline and the summary show it.
struct PipelinePosition {
  std::uint64_t step = 0;
  int stage_index = 0;            // the current stage, or where the pipeline stopped
  std::size_t stage_count = 0;
  std::string stage_name, stage_title;  // empty once finished
  double progress = 0;            // of the current stage, 0..1 (stage_progress)
  bool finished = false, failed = false;
};

class Session {
 public:
  static constexpr std::size_t kNarrationLines = 50;

  // scripted: the play clock advances a fixed 1/60 s per call of advance_play() and plays a
  // fixed number of steps at max speed, and poll_file() does nothing (a script's result does not
  // depend on the machine). clock: seconds, for the interactive play budget and the file poll
  // (default: a steady clock).
  explicit Session(bool scripted = true, std::function<double()> clock = {});

  // Called after every attempt to load a file (ok: it is now the open one; new_file: another
  // file than before, so the view should fit it) and after every go_to_beat().
  std::function<void(const std::string& path, bool ok, bool new_file)> on_load;
  std::function<void()> on_beat;

  // ---- files
  // Loads a domain file; on failure error() says why and the current state is kept. keep_step
  // re-runs the new pipeline to the current step, keeping the changed parameters (reload).
  void open(const std::string& path, bool keep_step = false);
  void reload();
  // Re-opens the file when it changed on disk (checked once a second; interactive only).
  void poll_file();
  bool watch_file = true;
  const std::string& path() const { return path_; }
  const std::string& domain_name() const { return domain_name_; }
  // The shipped lessons/domains/*.json and the open file's neighbours.
  const std::vector<std::string>& domain_list() const { return domain_list_; }

  // ---- lessons
  // Loads the lesson and its domain (with its overrides) and goes to the first beat; on failure
  // error() says why and the current state is kept.
  void open_lesson(const std::string& path);
  bool in_lesson() const { return lesson_.has_value(); }
  const Lesson* lesson() const { return lesson_ ? &*lesson_ : nullptr; }
  int beat() const { return beat_; }
  std::uint64_t beat_step() const { return beat_steps_.empty() ? 0 : beat_steps_[std::size_t(beat_)]; }
  // Beat index from 0 (clamped): seeks to its step and stops playing; the view takes its layers
  // and camera in on_beat.
  void go_to_beat(int index);
  void next_beat() { go_to_beat(beat_ + 1); }
  // The current beat's Scene as `hymesh lesson` draws it (its labels, its hidden layers); empty
  // outside a lesson.
  Scene beat_scene() const;
  // The current beat's camera box as its lesson page frames it (io/lesson.hpp beat_view).
  std::optional<BBox> beat_view() const;
  // The size a beat's chart is laid out for (the lesson pages' 720x480 until the view sets the
  // canvas's): a histogram beat shown in a 514 px wide canvas had its legend cut and overlapping.
  void set_figure_size(int width, int height) { figure_w_ = width, figure_h_ = height; }
  // At a beat whose figure is a chart, at its step: the chart is what draw() returns.
  bool at_chart_beat() const;
  // The overrides of the beat shown (on top of the lesson's), empty outside a lesson.
  const std::vector<std::string>& beat_overrides() const { return beat_overrides_; }
  void previous_beat() { go_to_beat(beat_ - 1); }

  // ---- parameters
  // A parameter by name (a JSON path of the domain such as "density.terms[0].h0", or a pipeline
  // option such as "smoothing_sweeps"): re-runs the pipeline to the same step (clamped to its
  // end). A bad value, or a stage that stops before that step, leaves the last good state and
  // sets error(). False when it was not applied.
  bool set_parameter(const std::string& name, const std::string& value);
  void reset_parameters();
  // The domain's parameters then the pipeline options, with their current values.
  std::vector<Parameter> parameters() const;
  bool has_domain_parameters() const { return !parameters_.empty(); }
  std::size_t changed_parameter_count() const { return overrides_.size(); }

  // ---- compare mode (session_compare.cpp): a second pipeline B, this one with the overrides of
  // `text` ("PATH=VALUE PATH=VALUE", io/compare_run.hpp: triangulator=lo, smoothing_sweeps=0,
  // zones[0].distribution=uniform, ...), kept at the same stage position as this one whatever
  // moves it (step, back, seek, play, a beat), and drawn beside it: draw() is then the compare
  // figure (scene/compare_figure.hpp) laid out for the canvas, at_chart_beat() is true and
  // beat_view() its box. An empty text ends it. A bad override sets error() and changes nothing.
  // A lesson beat with "compare" turns it on with the beat's overrides, and off when left.
  bool set_compare(const std::string& text);
  bool comparing() const { return compare_ != nullptr; }
  const std::string& compare_text() const { return compare_text_; }
  // B, moved to A's position (nullptr when not comparing).
  const Pipeline* compare_pipeline() const;

  // ---- stepping and playing
  void step_forward(std::uint64_t n);
  void step_back(std::uint64_t n);
  void seek(std::uint64_t n);
  void run_to_stage(const std::string& name);  // behind: its first step; ahead: until it starts
  void run_to_stage_end();
  void run_all();
  void set_playing(bool on);
  bool playing() const { return playing_; }
  void set_speed(double steps_per_second, bool max_speed);
  float speed() const { return speed_; }
  bool max_speed() const { return max_speed_; }
  // One frame of play: steps at the speed for the time since the last call (or 1/60 s when
  // scripted); at max speed, as many as fit in the play budget (2000 when scripted).
  void advance_play();
  static constexpr double kPlayBudgetSeconds = 0.012;
  // Granularity: "operation" (false, whole steps) or "sub-step" (true): step_forward and
  // step_back then move by sub-steps (Pipeline::sub_step_forward; a Bowyer-Watson walk triangle
  // by triangle, each in-circle test, ...). Playing and seeking stay by whole steps.
  void set_sub_steps(bool on);
  bool sub_steps() const { return sub_steps_; }
  // At a sub-step: "sub-step K of N: " and its narration; "" at a whole step.
  std::string sub_step_text() const;

  // ---- run until the next event (stages/run_until.hpp; session_events.cpp)
  // Steps to the next step that is such an event (narration is always on in the viewer) and
  // stops playing; true when found. Not found: back where it was, and status() says so ("no
  // recovery flip after step 12 (the pipeline ends at step 900)").
  bool run_until(const UntilTarget& target);
  // The steps that are events of a kind, over the whole pipeline, for the timeline's marks:
  // found once per pipeline and kind by a copy of it run with narration, for at most
  // kMarkScanSteps steps (scanned_to says how far, complete whether to the end) and, interactive,
  // about kMarkScanSeconds; the first kMaxMarks steps are kept, count is all that were found.
  struct EventMarks {
    UntilTarget target;
    std::vector<std::uint64_t> steps;
    std::uint64_t count = 0, scanned_to = 0;
    bool complete = false;
    std::vector<StageInfo> stages;  // the copy's, after the scan: where each stage began
  };
  static constexpr std::uint64_t kMarkScanSteps = 2'000'000;
  static constexpr double kMarkScanSeconds = 1.5;
  static constexpr std::size_t kMaxMarks = 2000;
  const EventMarks& event_marks(const UntilTarget& target);

  // ---- the pipeline's state
  bool loaded() const { return pipeline_ != nullptr; }
  const Pipeline* pipeline() const { return pipeline_.get(); }
  std::uint64_t step() const { return pipeline_ ? pipeline_->step_count() : 0; }
  // The step the view shows: step() + 1 at a sub-step (Pipeline::shown_step), else step().
  std::uint64_t shown_step() const { return pipeline_ ? pipeline_->shown_step() : 0; }
  PipelinePosition position() const;
  const std::vector<StageInfo>& stages() const;
  // How far stage `index` is, 0..1: its steps so far over its step count, once a run of the same
  // pipeline in the background has counted them (scripted: waited for), else the stage's own
  // estimate (Stage::progress); 1 when finished, 0 before it starts.
  double stage_progress(int index) const;
  // The timeline's line of where the pipeline stands, naming the stage whose work is drawn as
  // the view's title does (Pipeline::caption): "Structured zones H(u,v): step 466   stage 2/6,
  // 39%"; "...   stage 1/6 done, next: Structured zones H(u,v)" before the next stage's first
  // step; the caption alone at the end or after a stage stopped.
  std::string status_line() const;
  // The window's title: the lesson, its beat and the step ("hymesh-view - 6. Advancing-front
  // point generation - beat 1/5 The initial front - step 106"), or the file and the step.
  std::string window_title() const;
  Scene draw(bool labels) const;  // empty without a domain
  const std::deque<NarrationLine>& narration() const { return narration_; }
  // The typed events of the step shown (at a sub-step, the step being shown in parts), one line each (describe_event), the first `limit` of them;
  // the inspector lists them. Empty before the first step.
  std::vector<std::string> step_events(std::size_t limit = 200) const;
  std::size_t step_event_count() const;
  // Bumped whenever what the view draws may have changed (a step, another pipeline, the
  // inspector rebuilt, a highlight or pin changed).
  std::uint64_t revision() const { return revision_; }

  // ---- errors, warnings, status
  // A bad file, lesson or parameter (the last good state stays); empty when none.
  const std::string& error() const { return error_; }
  bool error_is_parameter() const { return error_is_parameter_; }
  void dismiss_error() { error_.clear(); }
  // The error of a stage that stopped, or empty.
  std::string stage_error() const;
  // The domain reader's warnings, then the pipeline's so far (each once).
  std::vector<std::string> warnings() const;
  const std::string& status() const { return status_; }
  void set_status(std::string s) { status_ = std::move(s); }

  // ---- inspection of the assembled mesh
  const MeshInspector& inspector();  // built for the current step on demand
  // Highlights the elements of one bar of a Quality histogram (which: MeshInspector index;
  // which or bin < 0 clears).
  void select_histogram_bin(int which, int bin);
  int selected_histogram() const { return selected_histogram_; }
  int selected_bin() const { return selected_bin_; }
  const std::vector<ElementRef>& selected_elements() const { return selected_elements_; }
  void pin(std::optional<Vec2> world);
  // A click's pin: an item of the current step within tolerance (world units) is pinned too.
  void pin(std::optional<Vec2> world, double tolerance);
  // The items of the current step (inspector.hpp step_items), and the one the pin is on: the
  // in-progress state the assembled mesh does not hold yet (mid-Delaunay it has no element).
  std::vector<StepItem> step_items() const;
  std::optional<StepItem> pinned_step_item() const;
  const std::optional<Vec2>& pinned() const { return pinned_; }
  std::optional<ElementRef> pinned_element();
  // Writes the assembled mesh as .msh or .vtu (as `hymesh mesh`); false with the reason in
  // status().
  bool export_mesh(const std::string& path);

  // ---- exercises: predict the next step (stages/exercise.hpp; session_exercise.cpp)
  struct Exercise {
    ExerciseTruth truth;
    ExerciseGuess guess;
    bool revealed = false;
    ExerciseResult result;
    int beat = 0;  // the lesson beat (from 1) that asks it, 0 for one started by hand
  };
  // Asks the next step of this kind: at the current step when its next step is one, else at the
  // next question of the kind ahead (seeking there). False, with the reason in status(), when
  // there is none before the kind's stage ends. A lesson's exercise beat starts its own.
  bool start_exercise(ExerciseKind kind);
  // A click at a world point while asking: next-point puts the guess there, cavity toggles the
  // triangle under it, flip takes the edge nearest it within pick_distance. False: not taken.
  bool exercise_click(Vec2 world, double pick_distance);
  // Scores the guess, shows the step (seeks to the answer) with the guess beside the truth and
  // adds the score to the session's list. False when there is nothing to reveal.
  bool reveal_exercise();
  void end_exercise();
  // The exercise of the current pipeline (nullptr: none); asking: not revealed and at its step.
  const Exercise* exercise() const;
  bool exercise_asking() const;
  const std::vector<ExerciseRecord>& exercise_scores() const { return scores_; }
  // Writes the scores as CSV (exercise_scores_csv); false with the reason in status().
  bool export_scores(const std::string& path);

  // One line for scripts and logs: "step N, STAGE" or "step N, finished", the pinned point, the
  // beat, the highlighted bar, the number of warnings and any error.
  std::string summary() const;

 private:
  static std::string error_text(const std::exception& e);
  std::unique_ptr<Pipeline> make_pipeline(const std::map<std::string, std::string>& overrides,
                                          const PipelineOptions& options, std::uint64_t step) const;
  std::unique_ptr<Pipeline> make_pipeline(const std::vector<std::string>& beat_overrides,
                                          const std::map<std::string, std::string>& overrides,
                                          const PipelineOptions& options, std::uint64_t step) const;
  void load(const std::string& path, bool keep_step, std::vector<std::string> base_overrides);
  void replace_pipeline(std::unique_ptr<Pipeline> p, std::map<std::string, std::string> overrides,
                        const PipelineOptions& options, std::string status);
  void resolve_beats();
  void refresh_domain_list();
  void record_step();
  void after_move(std::uint64_t from);
  template <class Pred> void step_while(Pred keep_going);
  void changed() { ++revision_; }
  Scene with_exercise(Scene drawn) const;  // the exercise's question or reveal, at its steps
  const std::vector<std::uint64_t>* stage_totals() const;

  // Counts every stage's steps by running a copy of the pipeline to its end on its own thread
  // (stopped and joined when dropped).
  class StageCount {
   public:
    StageCount(std::shared_ptr<const Domain> domain, const PipelineOptions& options);
    // The step count of each stage (kUnknown for one the run did not finish), or nullptr while
    // the run goes on; wait: until it has ended.
    const std::vector<std::uint64_t>* totals(bool wait) const;
    static constexpr std::uint64_t kUnknown = ~0ull;

   private:
#ifdef __EMSCRIPTEN__
    // The page has no threads (they need a cross-origin isolated site): the copy advances for a
    // few milliseconds whenever totals() is asked without waiting, i.e. once a frame.
    mutable std::vector<std::uint64_t> totals_;
    mutable std::atomic<bool> done_{false};
    mutable std::unique_ptr<Pipeline> pending_;
#else
    std::vector<std::uint64_t> totals_;
    std::atomic<bool> done_{false};
    std::jthread thread_;  // last: stopped and joined before the rest goes
#endif
  };

  bool scripted_;
  std::function<double()> clock_;

  std::string path_, domain_name_;
  std::unique_ptr<Pipeline> pipeline_;
  std::uint64_t pipeline_serial_ = 0;  // bumped whenever pipeline_ is replaced
  std::optional<std::filesystem::file_time_type> mtime_;
  double next_poll_ = 0;
  std::vector<std::string> domain_list_;

  // The domain document as read, the lesson's overrides of it, the Parameters panel's own
  // overrides (by name, so each name holds its latest value) and the pipeline options.
  nlohmann::json doc_;
  std::string base_dir_;
  std::vector<std::string> base_overrides_;
  int figure_w_ = kLessonFigureWidth, figure_h_ = kLessonFigureHeight;
  std::vector<std::string> beat_overrides_;  // the current beat's, applied after the lesson's
  std::map<std::string, std::string> overrides_;
  PipelineOptions options_;
  std::vector<Parameter> parameters_;  // of the current domain

  std::optional<Lesson> lesson_;
  std::vector<std::uint64_t> beat_steps_;
  int beat_ = 0;

  bool playing_ = false, max_speed_ = false;
  bool sub_steps_ = false;
  float speed_ = 30;
  double play_accum_ = 0, last_time_ = 0;
  std::deque<NarrationLine> narration_;

  std::string error_;
  bool error_is_parameter_ = false;  // error_ came from a parameter, not a file
  std::string status_;
  std::uint64_t revision_ = 0;

  MeshInspector inspector_;
  std::uint64_t inspected_serial_ = ~0ull, inspected_step_ = ~0ull;
  double inspected_time_ = -1e9;
  int selected_histogram_ = -1, selected_bin_ = -1;
  std::vector<ElementRef> selected_elements_;
  std::optional<Vec2> pinned_;
  double pin_tolerance_ = 0;
  std::optional<EventMarks> marks_;
  std::uint64_t marks_serial_ = ~0ull;

  std::optional<Exercise> exercise_;
  std::uint64_t exercise_serial_ = ~0ull;  // the pipeline it was asked on
  std::vector<ExerciseRecord> scores_;

  // Compare mode: B, its stage table at its end, the overrides, the labels, and the position of
  // A (serial, step) it was last moved to; rebuilt when A's pipeline is replaced.
  void build_compare(const std::vector<CompareOverride>& overrides) const;
  void sync_compare() const;
  Scene compare_scene(bool labels) const;
  mutable std::unique_ptr<Pipeline> compare_;
  mutable std::vector<StageInfo> compare_stages_;
  mutable std::uint64_t compare_total_ = 0, compare_serial_ = ~0ull, compare_synced_ = ~0ull;
  mutable std::string compare_label_a_;
  std::vector<CompareOverride> compare_overrides_;
  std::string compare_text_;
  bool compare_from_beat_ = false;

  mutable std::unique_ptr<StageCount> stage_count_;  // of the pipeline of stage_count_serial_
  mutable std::uint64_t stage_count_serial_ = ~0ull;
};

}  // namespace hymesh::viewer
