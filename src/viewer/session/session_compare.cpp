// The viewer session's compare mode (see session.hpp): pipeline B built from the same document
// with the compare overrides, run once to its end for its stage table, then moved lazily to A's
// stage position whenever the view asks for the figure; the figure is scene/compare_figure.hpp's.
// No paper equation: presentation only.
#include "viewer/session/session.hpp"

#include "io/domain_json.hpp"
#include "io/input_error.hpp"
#include "scene/compare_figure.hpp"
#include "stages/assemble.hpp"

#include <sstream>

namespace hymesh::viewer {

bool Session::set_compare(const std::string& text) {
  if (text.find_first_not_of(" \t") == std::string::npos) {
    if (compare_) status_ = "compare off";
    compare_.reset();
    compare_overrides_.clear();
    compare_text_.clear();
    compare_from_beat_ = false;
    changed();
    return true;
  }
  try {
    if (!pipeline_) throw InputError("compare: no domain loaded");
    std::vector<CompareOverride> overrides;
    std::istringstream in(text);
    for (std::string word; in >> word;) overrides.push_back(parse_compare_override(word, "compare"));
    build_compare(overrides);
    compare_overrides_ = std::move(overrides);
    compare_text_ = text;
    compare_from_beat_ = false;
    status_ = "comparing with " + compare_label_b(compare_overrides_);
    changed();
    return true;
  } catch (const std::exception& e) {
    error_ = error_text(e);
    error_is_parameter_ = true;
    return false;
  }
}

void Session::build_compare(const std::vector<CompareOverride>& overrides) const {
  std::vector<std::string> sets = beat_overrides_;
  for (std::string& s : compare_domain_sets(overrides)) sets.push_back(std::move(s));
  std::unique_ptr<Pipeline> b = make_pipeline(sets, overrides_, compare_options(options_, overrides), 0);
  b->run_to_end();
  nlohmann::json doc = doc_;
  for (const std::string& o : base_overrides_) apply_override(doc, o, path_);
  for (const std::string& o : beat_overrides_) apply_override(doc, o, path_);
  for (const auto& [name, value] : overrides_) apply_override(doc, name + "=" + value, path_);
  compare_label_a_ = compare_label_a(doc, options_, overrides);
  compare_stages_ = b->stages();
  compare_total_ = b->step_count();
  compare_ = std::move(b);
  compare_serial_ = pipeline_serial_;
  compare_synced_ = ~0ull;
}

void Session::sync_compare() const {
  if (!compare_ || !pipeline_) return;
  if (compare_serial_ != pipeline_serial_) {
    // A's pipeline was replaced (a parameter, a beat's variant): B follows its document.
    try {
      build_compare(compare_overrides_);
    } catch (const std::exception&) {
      compare_.reset();  // the overrides do not apply to the new document (another file): off
      return;
    }
  }
  const std::uint64_t step = pipeline_->step_count();
  if (compare_synced_ == step) return;
  // A's stage position: N steps into its current stage, or the end.
  StagePosition at;
  if (pipeline_->finished() && !pipeline_->failed()) {
    at.end = true;
  } else {
    const std::size_t index = std::min<std::size_t>(std::size_t(pipeline_->current_stage_index()), pipeline_->stages().size() - 1);
    const StageInfo& s = pipeline_->stages()[index];
    at.stage = s.name;
    at.step = s.started ? step - s.first_step : 0;
  }
  std::uint64_t target = compare_total_;
  try {
    target = compare_step(at, compare_stages_, compare_total_, "compare");
  } catch (const InputError&) {
    // B never reaches that stage: it is shown where it stopped.
  }
  compare_->seek(target);
  compare_synced_ = step;
}

const Pipeline* Session::compare_pipeline() const {
  sync_compare();
  return compare_.get();
}

Scene Session::compare_scene(bool labels) const {
  sync_compare();
  if (lesson_) {
    const LessonBeat& beat = lesson_->beats[std::size_t(beat_)];
    if (!beat.compare.empty() && compare_from_beat_ && pipeline_->step_count() == beat_step())
      return beat_compare_scene(*pipeline_, *compare_, beat, figure_w_, figure_h_);
  }
  Pipeline::DrawOptions options;
  options.labels = labels;
  CompareFigureInput in;
  in.a = {pipeline_->draw(options), compare_label_a_, pipeline_->caption(options), std::nullopt};
  in.b = {compare_->draw(options), compare_label_b(compare_overrides_), compare_->caption(options), std::nullopt};
  const Pipeline* ps[2] = {pipeline_.get(), compare_.get()};
  if (ps[0]->finished() && ps[1]->finished() && !ps[0]->failed() && !ps[1]->failed()) {
    in.measure = find_quality_measure("min-angle");
    for (int k = 0; k < 2; ++k) {
      const HybridMesh mesh = assemble_mesh(ps[k]->state());
      (k ? in.b : in.a).histogram =
          make_histogram(quality_values(mesh, in.measure->measure), in.measure->lo, in.measure->hi, in.measure->bins);
    }
  }
  in.title = domain_name_ + ": A vs B";
  return compare_figure(std::move(in), figure_w_, figure_h_).scene;
}

}  // namespace hymesh::viewer
