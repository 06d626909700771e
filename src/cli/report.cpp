// Warnings, failures and stage titles of a pipeline run (see report.hpp).
#include "cli/report.hpp"
#include "io/input_error.hpp"
#include <cstdio>
#include <set>
#include <vector>

namespace hymesh {

namespace {
std::FILE* g_messages = nullptr;
std::set<std::string> g_printed_warnings;
bool g_skip_teardown = false;
std::vector<std::shared_ptr<void>>* g_kept = nullptr;  // never deleted: the process's end frees it
}  // namespace

void skip_teardown_at_exit() { g_skip_teardown = true; }

void keep_until_exit(std::shared_ptr<void> object) {
  if (!g_skip_teardown) return;  // object is destroyed here
  if (!g_kept) g_kept = new std::vector<std::shared_ptr<void>>;
  g_kept->push_back(std::move(object));
}

std::FILE* message_stream() { return g_messages ? g_messages : stderr; }

void begin_run(std::FILE* messages) {
  g_messages = messages;
  g_printed_warnings.clear();
}

void print_warning(const std::string& warning) {
  if (g_printed_warnings.insert(warning).second) std::fprintf(message_stream(), "hymesh: warning: %s\n", warning.c_str());
}

void print_warnings(const Domain& domain) {
  for (const std::string& w : domain.warnings) print_warning(w);
}

void print_warnings(const Pipeline& p) {
  print_warnings(*p.state().domain);
  for (const std::string& w : p.state().warnings) print_warning(w);
}

bool failure_is_input_fault(const Pipeline& p) { return p.failed() && !p.state().internal_error; }

std::string failed_stage(const Pipeline& p) {
  if (!p.failed()) return "";
  for (const StageInfo& s : p.stages())
    if (s.started && !s.finished) return s.name;
  return "";
}

void throw_if_failed(const Pipeline& p) {
  if (!p.failed()) return;
  print_warnings(p);
  if (failure_is_input_fault(p)) throw InputError(p.state().error);
  throw InternalError(p.state().error);
}

const StageInfo* current_stage(const Pipeline& p) {
  return p.finished() ? nullptr : &p.stages()[size_t(p.current_stage_index())];
}

void throw_if_failed_internally(const Pipeline& p) {
  if (p.failed() && !failure_is_input_fault(p)) throw_if_failed(p);
}

std::string current_stage_title(const Pipeline& p) {
  const StageInfo* s = current_stage(p);
  return s ? s->title : "pipeline finished";
}

}  // namespace hymesh
