// Benchmark of the whole hybrid pipeline of the paper (§3: boundary sampling, structured rings
// H(u,v), advancing-front points, Delaunay insertion, recovery, smoothing, assembly) on NACA0012
// with 8 quadrilateral layers (lessons/domains/naca0012-8-layers.json, paper Fig. 4).
// The element count is set by scaling the density: every term's h0, growth, hmin and hmax are
// multiplied by one factor f, so h becomes f*h and the count grows about like 1/f². The factor
// for each target size is found from the previous run's count (the first from f = 1).
// Each run happens in a child process (this program re-executed with --child), so the peak
// resident memory (getrusage ru_maxrss) is that run's alone.
// Reports per stage seconds, elements/s (elements = quads + triangles of the final mesh) and the
// peak RSS when the stage ended (which stage sets the peak; the assembly's figure is taken before
// mesh_stats and its check_mesh, which the overall peak includes), the total, peak memory and
// bytes per element, and for the 100k case the stepping mode (narration on, checkpoints as in the
// viewer) against batch mode.
// Usage: pipeline_bench [DOMAIN.json] [--sizes 10000,100000,1000000] [--no-stepping]
//        pipeline_bench --child FACTOR [--narrate] [DOMAIN.json]   (one run, one result line)
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "io/domain_json.hpp"
#include "mesh/hybrid_mesh.hpp"
#include "stages/assemble.hpp"
#include "stages/pipeline.hpp"

using namespace hymesh;

namespace {

// The shipped domain, found from the working directory (the source tree) or from the build
// directory next to it.
std::string default_domain() {
  const std::string relative = "lessons/domains/naca0012-8-layers.json";
  for (const std::string prefix : {"", "../", "../../"})
    if (access((prefix + relative).c_str(), R_OK) == 0) return prefix + relative;
  return relative;
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// CPU seconds of this process: the machine may be shared, wall time then overstates the cost.
double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

long peak_rss_kib() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss;  // KiB on Linux
}

// One run: prints "RESULT factor=.. elements=.. quads=.. triangles=.. rss_kib=.. assemble=..
// total=.. stage:NAME=SECONDS ..." on one line.
int run_child(double factor, bool narrate, const std::string& path) {
  auto domain = std::make_shared<Domain>(read_domain_file(path));
  for (DensityTerm& t : domain->density.terms) {
    t.h0 *= factor;
    t.growth *= factor;
    t.hmin *= factor;
    t.hmax *= factor;
  }
  std::shared_ptr<const Domain> shared = domain;
  PipelineOptions options;
  options.narrate = narrate;
  const auto start = std::chrono::steady_clock::now();
  const double cpu_start = cpu_seconds();
  Pipeline p(shared, options);
  std::ostringstream stages;
  for (const std::string& name : Pipeline::stage_names()) {
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = cpu_seconds();
    p.run_to_stage_end(name);
    stages << " stage:" << name << '=' << seconds_since(t0) << ',' << cpu_seconds() - c0 << ',' << peak_rss_kib();
    if (p.failed()) break;
  }
  if (p.failed()) {
    std::fprintf(stderr, "pipeline_bench: the pipeline failed: %s\n", p.state().error.c_str());
    return 1;
  }
  const auto t_assemble = std::chrono::steady_clock::now();
  const double c_assemble = cpu_seconds();
  const HybridMesh mesh = assemble_mesh(p.state());
  const double assemble = seconds_since(t_assemble), assemble_cpu = cpu_seconds() - c_assemble;
  const double total = seconds_since(start), total_cpu = cpu_seconds() - cpu_start;
  const long assembled_rss_kib = peak_rss_kib();
  const MeshStats s = mesh_stats(mesh);
  const long rss_kib = peak_rss_kib();
  // Stepping mode: what going back costs, as the viewer's back and seek do it (restore the latest
  // checkpoint before the target, replay from there): eight seeks backwards from the end to
  // places spread over the run, the slowest one's seconds and the most steps one replayed.
  double seek_max = 0;
  std::uint64_t seek_replayed = 0;
  const std::uint64_t end = p.step_count();
  if (narrate) {
    for (int k = 7; k >= 0; --k) {
      const auto t0 = std::chrono::steady_clock::now();
      p.seek(end * std::uint64_t(2 * k + 1) / 16);
      seek_max = std::max(seek_max, seconds_since(t0));
      seek_replayed = std::max(seek_replayed, p.last_seek_replayed());
    }
  }
  std::printf("RESULT factor=%.17g elements=%zu quads=%zu triangles=%zu nodes=%zu rss_kib=%ld checkpoints=%zu "
              "checkpoint_kib=%zu seek=%.6f,%llu steps=%llu "
              "min_angle=%.3f mean_radius_ratio=%.4f conforming=%d assemble=%.6f,%.6f,%ld total=%.6f,%.6f%s\n",
              factor, size_t(s.quads + s.triangles), size_t(s.quads), size_t(s.triangles), size_t(s.nodes),
              rss_kib, p.checkpoint_count(), p.checkpoint_bytes() / 1024, seek_max,
              static_cast<unsigned long long>(seek_replayed), static_cast<unsigned long long>(end),
              s.min_angle_deg, s.mean_radius_ratio, int(s.conforming), assemble, assemble_cpu, assembled_rss_kib, total,
              total_cpu, stages.str().c_str());
  return 0;
}

// A stage's wall and CPU seconds, and the peak RSS of the run when it ended (where the peak is).
struct Seconds {
  double wall = 0, cpu = 0;
  long peak_kib = 0;
};

Seconds parse_seconds(const std::string& text) {
  Seconds s;
  std::istringstream in(text);
  std::string field;
  if (std::getline(in, field, ',')) s.wall = std::stod(field);
  if (std::getline(in, field, ',')) s.cpu = std::stod(field);
  if (std::getline(in, field, ',')) s.peak_kib = std::stol(field);
  return s;
}

struct RunResult {
  bool ok = false;
  double factor = 0, min_angle = 0, radius_ratio = 0;
  Seconds total, assemble;
  size_t elements = 0, quads = 0, triangles = 0, checkpoints = 0, checkpoint_kib = 0, steps = 0, seek_replayed = 0;
  double seek_seconds = 0;
  long rss_kib = 0;
  std::vector<std::pair<std::string, Seconds>> stages;
};

RunResult parse_result(const std::string& line) {
  RunResult r;
  std::istringstream in(line);
  std::string word;
  in >> word;
  if (word != "RESULT") return r;
  while (in >> word) {
    const size_t eq = word.find('=');
    if (eq == std::string::npos) continue;
    const std::string key = word.substr(0, eq), value = word.substr(eq + 1);
    if (key.rfind("stage:", 0) == 0) r.stages.emplace_back(key.substr(6), parse_seconds(value));
    else if (key == "factor") r.factor = std::stod(value);
    else if (key == "elements") r.elements = std::stoul(value);
    else if (key == "quads") r.quads = std::stoul(value);
    else if (key == "triangles") r.triangles = std::stoul(value);
    else if (key == "rss_kib") r.rss_kib = std::stol(value);
    else if (key == "checkpoints") r.checkpoints = std::stoul(value);
    else if (key == "checkpoint_kib") r.checkpoint_kib = std::stoul(value);
    else if (key == "steps") r.steps = std::stoul(value);
    else if (key == "seek") {
      const size_t comma = value.find(',');
      r.seek_seconds = std::stod(value.substr(0, comma));
      r.seek_replayed = std::stoul(value.substr(comma + 1));
    }
    else if (key == "min_angle") r.min_angle = std::stod(value);
    else if (key == "mean_radius_ratio") r.radius_ratio = std::stod(value);
    else if (key == "assemble") r.assemble = parse_seconds(value);
    else if (key == "total") r.total = parse_seconds(value);
  }
  r.ok = r.elements > 0;
  return r;
}

// Re-executes this program with --child and reads its result line from a pipe.
RunResult spawn(double factor, bool narrate, const std::string& path) {
  int fds[2];
  if (pipe(fds) != 0) return {};
  std::fflush(stdout);
  const pid_t pid = fork();
  if (pid == 0) {
    dup2(fds[1], 1);
    close(fds[0]);
    close(fds[1]);
    char factor_text[64];
    std::snprintf(factor_text, sizeof factor_text, "%.17g", factor);
    std::vector<const char*> args = {"pipeline_bench", "--child", factor_text};
    if (narrate) args.push_back("--narrate");
    args.push_back(path.c_str());
    args.push_back(nullptr);
    execv("/proc/self/exe", const_cast<char* const*>(args.data()));
    _exit(127);
  }
  close(fds[1]);
  std::string output;
  char buf[4096];
  for (ssize_t n; (n = read(fds[0], buf, sizeof buf)) > 0;) output.append(buf, size_t(n));
  close(fds[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) return {};
  return parse_result(output);
}

void print_seconds(const char* name, Seconds t, size_t elements) {
  std::printf("    %-10s %9.4f s wall %9.4f s cpu  %12.0f elements/s (wall)  peak RSS so far %7.1f MiB\n", name, t.wall,
              t.cpu, t.wall > 0 ? double(elements) / t.wall : 0.0, double(t.peak_kib) / 1024.0);
}

void print_run(const char* label, const RunResult& r) {
  std::printf("%s: factor %.5f  %zu elements (%zu quads, %zu triangles)  total %.3f s wall (%.3f s cpu)  "
              "%.0f elements/s  peak RSS %.1f MiB  %.0f bytes/element  min angle %.2f deg  "
              "mean radius ratio %.4f  checkpoints %zu\n",
              label, r.factor, r.elements, r.quads, r.triangles, r.total.wall, r.total.cpu,
              double(r.elements) / r.total.wall, double(r.rss_kib) / 1024.0,
              double(r.rss_kib) * 1024.0 / double(r.elements), r.min_angle, r.radius_ratio, r.checkpoints);
  for (const auto& [name, secs] : r.stages) print_seconds(name.c_str(), secs, r.elements);
  print_seconds("assemble", r.assemble, r.elements);
}

// Elements as a function of x = 1/f: about A x² (triangles, by area) + B x (quads and boundary,
// by length). A and B from two runs, then x solves A x² + B x = target.
double factor_for(const RunResult& r1, const RunResult& r2, double target) {
  const double x1 = 1 / r1.factor, x2 = 1 / r2.factor;
  const double e1 = double(r1.elements) / x1, e2 = double(r2.elements) / x2;
  const double a = x1 != x2 ? (e1 - e2) / (x1 - x2) : 0.0, b = e1 - a * x1;
  if (!(a > 0)) return r2.factor * std::sqrt(double(r2.elements) / target);
  return 2 * a / (-b + std::sqrt(b * b + 4 * a * target));
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (!args.empty() && args[0] == "--child") {
    if (args.size() < 2) return 2;
    const double factor = std::stod(args[1]);
    bool narrate = false;
    std::string path = default_domain();
    for (size_t i = 2; i < args.size(); ++i) {
      if (args[i] == "--narrate") narrate = true;
      else path = args[i];
    }
    try {
      return run_child(factor, narrate, path);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "pipeline_bench: %s\n", e.what());
      return 1;
    }
  }
  std::string path = default_domain();
  std::vector<double> sizes = {1e4, 1e5, 1e6};
  bool stepping = true;
  for (size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--sizes" && i + 1 < args.size()) {
      sizes.clear();
      std::istringstream in(args[++i]);
      for (std::string item; std::getline(in, item, ',');) sizes.push_back(std::stod(item));
    } else if (args[i] == "--no-stepping") {
      stepping = false;
    } else {
      path = args[i];
    }
  }
  std::printf("pipeline_bench: %s, batch mode, each run in its own process\n", path.c_str());
  // Two calibration runs; then each target's factor comes from the two latest runs.
  RunResult older = spawn(1.0, false, path), previous = spawn(0.5, false, path);
  if (!older.ok || !previous.ok) {
    std::fprintf(stderr, "pipeline_bench: the calibration run failed\n");
    return 1;
  }
  for (double target : sizes) {
    const double factor = factor_for(older, previous, target);
    RunResult r = spawn(factor, false, path);
    if (!r.ok) {
      std::fprintf(stderr, "pipeline_bench: the run for %.0f elements failed\n", target);
      return 1;
    }
    char label[64];
    std::snprintf(label, sizeof label, "batch ~%.0fk", target / 1000);
    print_run(label, r);
    if (stepping && target == 1e5) {
      RunResult s = spawn(r.factor, true, path);
      if (!s.ok) {
        std::fprintf(stderr, "pipeline_bench: the stepping run failed\n");
        return 1;
      }
      print_run("stepping (narration on), same factor", s);
      std::printf("    %zu steps; checkpoints hold %.1f MiB beyond the live state; seeking back (8 places): slowest "
                  "%.3f s wall, at most %zu steps replayed\n",
                  s.steps, double(s.checkpoint_kib) / 1024.0, s.seek_seconds, s.seek_replayed);
      std::printf("    stepping / batch time ratio: %.2f wall, %.2f cpu\n", s.total.wall / r.total.wall,
                  s.total.cpu / r.total.cpu);
    }
    older = previous;
    previous = r;
  }
  return 0;
}
