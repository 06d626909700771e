// What the program tells the user about a pipeline run, in one place: its warnings (each printed
// once per run, on stderr), its failure (bad input, or an internal error that is not the input's
// fault), the exit statuses, and the one helper that reads the pipeline beyond its public API
// (which stage is current).
#pragma once
#include "stages/pipeline.hpp"
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>

namespace hymesh {

// The exit statuses of hymesh (README "Exit codes"). A run killed by a signal dies of it.
enum ExitStatus : int {
  kExitOk = 0,
  kExitFailure = 1,   // anything else that went wrong (e.g. no OpenGL context)
  kExitBadInput = 2,  // a bad command line or a bad input file: the user's to fix
  kExitInternal = 3,  // a broken invariant inside the pipeline: a bug to report
  kExitOutput = 4,    // an output file (or standard output) could not be written
  kExitOutOfMemory = 5,  // std::bad_alloc: the run needed more memory than it could get
};

// A failure that is not the input's fault: printed as "hymesh: internal error: ...", exit 3.
struct InternalError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Where the program's messages go: stderr, unless a run was begun with another stream (the
// command-line fuzz target reads them back). begin_run also forgets the warnings printed so far.
std::FILE* message_stream();
void begin_run(std::FILE* messages);
// Prints "hymesh: warning: W" on the message stream unless W was printed before in this run.
void print_warning(const std::string& warning);
// The domain's warnings and the pipeline's (state().warnings), each once.
void print_warnings(const Domain& domain);
void print_warnings(const Pipeline& p);

// Is p's failure the input's fault? The stage that failed says (PipelineState::internal_error):
// folds and crossings of the structured zones, the front's density limit are the input's; a
// stuck Delaunay front or a boundary segment that cannot be recovered are broken invariants.
bool failure_is_input_fault(const Pipeline& p);
// The stage a failed pipeline stopped in (the started stage that did not finish), or "".
std::string failed_stage(const Pipeline& p);
// If p failed: prints its warnings, then throws InputError or InternalError with state().error.
void throw_if_failed(const Pipeline& p);
// The same for an internal error only (render draws a state the input's fault stopped).
void throw_if_failed_internally(const Pipeline& p);

// The only place that reads the pipeline beyond its public API (current_stage_index()): the entry of
// stages() of the current stage (nullptr when finished), and its title ("Delaunay insertion",
// or "pipeline finished" at the end).
const StageInfo* current_stage(const Pipeline& p);
std::string current_stage_title(const Pipeline& p);

// Freeing at exit what the OS frees anyway: once main() has called skip_teardown_at_exit(), a
// command hands the big structures it is done with (a 1M-element pipeline state and mesh, some
// 0.1 s of destructors) to keep_until_exit(), which keeps them reachable from a global until the
// process ends (so LeakSanitizer reports no leak). Without that call (the command-line fuzz
// target runs many commands in one process) keep_until_exit() destroys them at once.
void skip_teardown_at_exit();
void keep_until_exit(std::shared_ptr<void> object);

}  // namespace hymesh
