// Benchmark (prints figures, asserts nothing) of everything `hymesh mesh` does after the
// pipeline at about 1M elements: NACA0012 (lessons/domains/naca0012.json, triangles only, the
// README's "hymesh mesh naca0012" row) with every density term's h, h0, growth, hmin and hmax
// scaled by --factor (default 0.0735, as bench/gmsh_compare.sh: about 1M triangles).
// In one process, phase by phase (wall and CPU seconds): the pipeline, the assembly, mesh_stats
// (the conformity check the command always runs, and the --stats figures), each writer (.msh,
// .vtu, .su2, binary .msh) formatting old (the printf writers these replaced, kept below as the
// reference, their bytes compared with the new ones) and new, each file written through
// AtomicOutput (write, fsync, rename), and the teardown the command skips now (destroying the
// mesh and the pipeline state). Then, for each --hymesh BINARY given (e.g. an old build and the
// new one), the whole command `BINARY mesh DOMAIN -o X.msh --stats X.json` in a child process:
// wall and CPU seconds, the pipeline's share (the stage seconds of --stats) and the rest.
// Usage: output_bench [DOMAIN.json] [--factor F] [--hymesh BINARY]... [--runs N] [--no-writers]
// (--no-writers: stop after mesh_stats and check_mesh).
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "io/atomic_file.hpp"
#include "io/domain_json.hpp"
#include "io/mesh_writers.hpp"
#include "io/names.hpp"
#include "mesh/hybrid_mesh.hpp"
#include "mesh/quality.hpp"
#include "stages/assemble.hpp"
#include "stages/pipeline.hpp"

using namespace hymesh;

namespace legacy {

// The writers as they were before io/number_format.hpp (one snprintf per line into a growing
// std::string), verbatim: the old side of the comparison and the reference of its bytes.
// Numbers only (user text is appended as std::string): the longest line, six %.17g, fits buf;
// a longer one would still be formatted whole by a second call.
void append(std::string& out, const char* fmt, auto... args) {
  char buf[256];
  const int n = std::snprintf(buf, sizeof buf, fmt, args...);
  if (n < 0) throw std::runtime_error("mesh writer: cannot format a number");
  if (size_t(n) < sizeof buf) return void(out.append(buf, size_t(n)));
  const size_t at = out.size();
  out.resize(at + size_t(n) + 1);
  std::snprintf(out.data() + at, size_t(n) + 1, fmt, args...);
  out.resize(at + size_t(n));
}

BBox mesh_box(const HybridMesh& m) {
  BBox b;
  for (Vec2 p : m.nodes) b.add(p);
  return b;
}

std::string legacy_msh41(const HybridMesh& m) {
  std::string out = "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n";
  const size_t nloops = m.boundary_names.size(), nzones = m.zone_names.size();
  out += "$PhysicalNames\n" + std::to_string(nloops + nzones) + "\n";
  for (size_t l = 0; l < nloops; ++l) out += "1 " + std::to_string(l + 1) + " " + msh_quoted_name(m.boundary_names[l]) + "\n";
  for (size_t z = 0; z < nzones; ++z)
    out += "2 " + std::to_string(nloops + z + 1) + " " + msh_quoted_name(m.zone_names[z]) + "\n";
  out += "$EndPhysicalNames\n";

  BBox box = mesh_box(m);
  out += "$Entities\n";
  append(out, "0 %zu %zu 0\n", nloops, nzones);
  for (size_t l = 0; l < nloops; ++l)
    append(out, "%zu %.17g %.17g 0 %.17g %.17g 0 1 %zu 0\n", l + 1, box.lo.x, box.lo.y, box.hi.x, box.hi.y, l + 1);
  for (size_t z = 0; z < nzones; ++z)
    append(out, "%zu %.17g %.17g 0 %.17g %.17g 0 1 %zu 0\n", z + 1, box.lo.x, box.lo.y, box.hi.x, box.hi.y,
           nloops + z + 1);
  out += "$EndEntities\n";

  const size_t nn = m.nodes.size();
  out += "$Nodes\n";
  append(out, "1 %zu 1 %zu\n", nn, nn);
  append(out, "2 1 0 %zu\n", nn);
  for (size_t i = 0; i < nn; ++i) append(out, "%zu\n", i + 1);
  for (Vec2 p : m.nodes) append(out, "%.17g %.17g 0\n", p.x, p.y);
  out += "$EndNodes\n";

  // Blocks: lines per loop, then triangles and quads per zone.
  std::vector<std::vector<size_t>> lines(nloops), tris(nzones), quads(nzones);
  for (size_t e = 0; e < m.boundary_edges.size(); ++e) lines[size_t(m.boundary_edges[e].boundary)].push_back(e);
  for (size_t t = 0; t < m.triangles.size(); ++t) tris[size_t(m.triangle_zone[t])].push_back(t);
  for (size_t q = 0; q < m.quads.size(); ++q) quads[size_t(m.quad_zone[q])].push_back(q);
  size_t blocks = 0, total = m.boundary_edges.size() + m.triangles.size() + m.quads.size();
  for (auto* group : {&lines, &tris, &quads})
    for (const auto& b : *group) blocks += !b.empty();
  out += "$Elements\n";
  append(out, "%zu %zu 1 %zu\n", blocks, total, total);
  size_t tag = 1;
  for (size_t l = 0; l < nloops; ++l) {
    if (lines[l].empty()) continue;
    append(out, "1 %zu 1 %zu\n", l + 1, lines[l].size());
    for (size_t e : lines[l]) append(out, "%zu %d %d\n", tag++, m.boundary_edges[e].a + 1, m.boundary_edges[e].b + 1);
  }
  for (size_t z = 0; z < nzones; ++z) {
    if (!tris[z].empty()) {
      append(out, "2 %zu 2 %zu\n", z + 1, tris[z].size());
      for (size_t t : tris[z]) {
        const auto& v = m.triangles[t];
        append(out, "%zu %d %d %d\n", tag++, v[0] + 1, v[1] + 1, v[2] + 1);
      }
    }
    if (!quads[z].empty()) {
      append(out, "2 %zu 3 %zu\n", z + 1, quads[z].size());
      for (size_t q : quads[z]) {
        const auto& v = m.quads[q];
        append(out, "%zu %d %d %d %d\n", tag++, v[0] + 1, v[1] + 1, v[2] + 1, v[3] + 1);
      }
    }
  }
  out += "$EndElements\n";
  return out;
}

std::string legacy_vtu(const HybridMesh& m) {
  const size_t ncells = m.quads.size() + m.triangles.size();
  std::string out =
      "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      "<UnstructuredGrid>\n";
  append(out, "<Piece NumberOfPoints=\"%zu\" NumberOfCells=\"%zu\">\n", m.nodes.size(), ncells);
  out += "<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (Vec2 p : m.nodes) append(out, "%.17g %.17g 0\n", p.x, p.y);
  out += "</DataArray>\n</Points>\n<Cells>\n<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  for (const auto& q : m.quads) append(out, "%d %d %d %d\n", q[0], q[1], q[2], q[3]);
  for (const auto& t : m.triangles) append(out, "%d %d %d\n", t[0], t[1], t[2]);
  out += "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  size_t off = 0;
  for (size_t q = 0; q < m.quads.size(); ++q) append(out, "%zu\n", off += 4);
  for (size_t t = 0; t < m.triangles.size(); ++t) append(out, "%zu\n", off += 3);
  out += "</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
  for (size_t q = 0; q < m.quads.size(); ++q) out += "9\n";
  for (size_t t = 0; t < m.triangles.size(); ++t) out += "5\n";
  out += "</DataArray>\n</Cells>\n<CellData Scalars=\"zone\">\n<DataArray type=\"Int32\" Name=\"zone\" format=\"ascii\">\n";
  for (int z : m.quad_zone) append(out, "%d\n", z);
  for (int z : m.triangle_zone) append(out, "%d\n", z);
  out += "</DataArray>\n<DataArray type=\"Float64\" Name=\"quality\" format=\"ascii\">\n";
  for (const auto& q : m.quads)
    append(out, "%.9g\n", quad_quality(m.nodes[size_t(q[0])], m.nodes[size_t(q[1])], m.nodes[size_t(q[2])], m.nodes[size_t(q[3])], 1).scaled_jacobian);
  for (const auto& t : m.triangles)
    append(out, "%.9g\n", triangle_quality(m.nodes[size_t(t[0])], m.nodes[size_t(t[1])], m.nodes[size_t(t[2])]).radius_ratio);
  out += "</DataArray>\n</CellData>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
  return out;
}

std::string legacy_su2(const HybridMesh& m) {
  // SU2 element types (VTK numbering): 3 line, 5 triangle, 9 quadrilateral; indices from 0.
  std::string out = "% hymesh: 2-D hybrid mesh, one marker per boundary name\nNDIME= 2\n";
  append(out, "NELEM= %zu\n", m.quads.size() + m.triangles.size());
  size_t element = 0;
  for (const auto& q : m.quads) append(out, "9 %d %d %d %d %zu\n", q[0], q[1], q[2], q[3], element++);
  for (const auto& t : m.triangles) append(out, "5 %d %d %d %zu\n", t[0], t[1], t[2], element++);
  append(out, "NPOIN= %zu\n", m.nodes.size());
  for (size_t i = 0; i < m.nodes.size(); ++i) append(out, "%.17g %.17g %zu\n", m.nodes[i].x, m.nodes[i].y, i);
  const std::vector<std::string> tags = su2_marker_tags(m.boundary_names);
  std::vector<std::vector<size_t>> edges(tags.size());
  for (size_t e = 0; e < m.boundary_edges.size(); ++e) edges[size_t(m.boundary_edges[e].boundary)].push_back(e);
  size_t markers = 0;
  for (const auto& list : edges) markers += !list.empty();
  append(out, "NMARK= %zu\n", markers);
  for (size_t l = 0; l < tags.size(); ++l) {
    if (edges[l].empty()) continue;
    out += "MARKER_TAG= " + tags[l] + "\n";
    append(out, "MARKER_ELEMS= %zu\n", edges[l].size());
    for (size_t e : edges[l]) append(out, "3 %d %d\n", m.boundary_edges[e].a, m.boundary_edges[e].b);
  }
  return out;
}


// mesh_stats' triangle loop as it was (triangle_quality, two atan2, for every triangle): the old
// side of the quality figures, compared with mesh_stats' to the last bit.
struct TriangleFigures {
  double min_angle = 180, max_angle = 0, radius_ratio_sum = 0;
  std::array<std::size_t, 6> histogram{};
  std::vector<double> zone_min;
  bool operator==(const TriangleFigures&) const = default;
};
TriangleFigures triangle_figures(const HybridMesh& m) {
  TriangleFigures f;
  const Histogram bins = make_histogram({}, 0, 60, int(f.histogram.size()));
  f.zone_min.assign(m.zone_names.size(), 180.0);
  for (size_t k = 0; k < m.triangles.size(); ++k) {
    const auto& t = m.triangles[k];
    const TriangleQuality tq = triangle_quality(m.nodes[size_t(t[0])], m.nodes[size_t(t[1])], m.nodes[size_t(t[2])]);
    f.min_angle = std::min(f.min_angle, tq.min_angle_deg);
    f.zone_min[size_t(m.triangle_zone[k])] = std::min(f.zone_min[size_t(m.triangle_zone[k])], tq.min_angle_deg);
    f.max_angle = std::max(f.max_angle, tq.max_angle_deg);
    ++f.histogram[size_t(bins.bin_of(tq.min_angle_deg))];
    f.radius_ratio_sum += tq.radius_ratio;
  }
  return f;
}

// check_mesh's coincident-node test as it was (every node sorted by x, y, index; 24 bytes a
// node), now taken only when its hash table finds a pair: the old side of that part.
bool coincident_by_sort(const HybridMesh& m) {
  struct Keyed {
    double x, y;
    int index;
  };
  std::vector<Keyed> order(m.nodes.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = {m.nodes[i].x, m.nodes[i].y, int(i)};
  std::sort(order.begin(), order.end(), [](const Keyed& p, const Keyed& q) {
    return p.x < q.x || (p.x == q.x && (p.y < q.y || (p.y == q.y && p.index < q.index)));
  });
  for (size_t i = 1; i < order.size(); ++i)
    if (order[i].x == order[i - 1].x && order[i].y == order[i - 1].y) return true;
  return false;
}

}  // namespace legacy

namespace {

std::string default_domain() {
  const std::string relative = "lessons/domains/naca0012.json";
  for (const std::string prefix : {"", "../", "../../"})
    if (access((prefix + relative).c_str(), R_OK) == 0) return prefix + relative;
  return relative;
}

double cpu_now() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

struct Timer {
  std::chrono::steady_clock::time_point wall = std::chrono::steady_clock::now();
  double cpu = cpu_now();
  double wall_s() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall).count(); }
  double cpu_s() const { return cpu_now() - cpu; }
};

void row(const char* what, double wall, double cpu, const char* note = "") {
  if (cpu < 0) std::printf("  %-56s %8.3f s wall  %s\n", what, wall, note);
  else std::printf("  %-56s %8.3f s wall %8.3f s cpu  %s\n", what, wall, cpu, note);
}

// The domain with its density scaled by factor, as gmsh_compare.sh writes it.
std::string scaled_domain(const std::string& source, double factor, const std::string& dir) {
  std::ifstream in(source);
  nlohmann::json doc = nlohmann::json::parse(in);
  for (auto& t : doc["density"]["terms"])
    for (const char* key : {"h", "h0", "growth", "hmin", "hmax"})
      if (t.contains(key)) t[key] = t[key].get<double>() * factor;
  const std::string path = dir + "/domain.json";
  std::ofstream(path) << doc.dump(1);
  return path;
}

void in_process(const std::string& domain_path, const std::string& dir, bool no_writers) {
  auto domain = std::make_shared<Domain>(read_domain_file(domain_path));
  std::printf("in one process (%s):\n", domain_path.c_str());
  Timer t;
  PipelineOptions batch;  // as hymesh mesh runs it: no narration, no checkpoints
  batch.narrate = false;
  auto p = std::make_unique<Pipeline>(std::shared_ptr<const Domain>(domain), batch);
  p->run_to_end();
  if (p->failed()) throw std::runtime_error("the pipeline failed: " + p->state().error);
  row("pipeline (batch)", t.wall_s(), t.cpu_s());
  t = {};
  auto m = std::make_unique<HybridMesh>(assemble_mesh(p->state()));
  row("assemble_mesh", t.wall_s(), t.cpu_s());
  std::printf("  %zu nodes, %zu triangles, %zu quads\n", m->nodes.size(), m->triangles.size(), m->quads.size());
  t = {};
  const legacy::TriangleFigures old_figures = legacy::triangle_figures(*m);
  row("old triangle quality loop (two atan2 a triangle)", t.wall_s(), t.cpu_s());
  t = {};
  const MeshStats s = mesh_stats(*m);
  row("mesh_stats (quality figures + check_mesh)", t.wall_s(), t.cpu_s(), s.conforming ? "conforming" : "NOT conforming");
  {
    legacy::TriangleFigures f{s.min_angle_deg, s.max_angle_deg, s.mean_radius_ratio * double(s.triangles),
                              s.min_angle_histogram, s.zone_min_angle_deg};
    f.radius_ratio_sum = old_figures.radius_ratio_sum / double(s.triangles) == s.mean_radius_ratio ? old_figures.radius_ratio_sum : -1;
    std::printf("  %s\n", f == old_figures ? "mesh_stats' triangle figures: the same as the old loop's, bit for bit"
                                           : "mesh_stats' triangle figures DIFFER FROM THE OLD LOOP'S");
  }
  t = {};
  const std::string problem = check_mesh(*m);
  row("  of which check_mesh", t.wall_s(), t.cpu_s());
  t = {};
  const bool coincident = legacy::coincident_by_sort(*m);
  row("  old coincident-node sort (now a hash table first)", t.wall_s(), t.cpu_s(), coincident ? "coincident nodes" : "");
  if (no_writers) return;

  struct Format {
    const char* name;
    std::string (*old_writer)(const HybridMesh&);
    std::string (*new_writer)(const HybridMesh&);
    const char* file;
    MeshFileOptions options;
  };
  const Format formats[] = {{".msh", legacy::legacy_msh41, mesh_to_msh41, "out.msh", {}},
                            {".vtu", legacy::legacy_vtu, mesh_to_vtu, "out.vtu", {}},
                            {".su2", legacy::legacy_su2, mesh_to_su2, "out.su2", {}},
                            {"binary .msh", nullptr, mesh_to_msh41_binary, "out-binary.msh", {true}}};
  for (const Format& f : formats) {
    std::string old_bytes;
    char label[96];
    if (f.old_writer) {
      t = {};
      old_bytes = f.old_writer(*m);
      std::snprintf(label, sizeof label, "%s old: snprintf into a std::string", f.name);
      row(label, t.wall_s(), t.cpu_s());
    }
    t = {};
    const std::string new_bytes = f.new_writer(*m);
    const double fw = t.wall_s(), fc = t.cpu_s();
    char note[96];
    std::snprintf(note, sizeof note, "%.1f MB%s", double(new_bytes.size()) / 1e6,
                  f.old_writer ? (new_bytes == old_bytes ? ", the same bytes as old" : ", BYTES DIFFER FROM OLD") : "");
    std::snprintf(label, sizeof label, "%s new: number_format pieces (+ a copy)", f.name);
    row(label, fw, fc, note);
    t = {};
    {
      AtomicOutput file(dir + "/old-" + f.file);
      file.write(old_bytes.empty() ? new_bytes : old_bytes);
      std::snprintf(label, sizeof label, "%s   write(2) of those bytes", f.name);
      row(label, t.wall_s(), t.cpu_s());
      t = {};
      file.commit();
      std::snprintf(label, sizeof label, "%s   AtomicOutput::commit (fsync, rename)", f.name);
      row(label, t.wall_s(), t.cpu_s());
    }
    t = {};
    write_mesh_file(*m, dir + "/" + f.file, f.options);
    std::snprintf(label, sizeof label, "%s new write_mesh_file (format + write)", f.name);
    row(label, t.wall_s(), t.cpu_s());
  }
  t = {};
  m.reset();
  p.reset();
  domain.reset();
  row("teardown: ~HybridMesh, ~Pipeline (old; skipped now)", t.wall_s(), t.cpu_s());
}

struct CommandRun {
  double wall = 0, cpu = 0, pipeline = 0;
  bool ok = false;
};

CommandRun run_command(const std::string& binary, const std::string& domain, const std::string& dir) {
  const std::string out = dir + "/cmd.msh", stats = dir + "/cmd.json";
  Timer t;
  const pid_t pid = fork();
  if (pid == 0) {
    std::vector<const char*> args = {binary.c_str(), "mesh", domain.c_str(), "-o", out.c_str(), "--stats", stats.c_str(), nullptr};
    execv(binary.c_str(), const_cast<char* const*>(args.data()));
    _exit(127);
  }
  int status = 0;
  rusage u{};
  wait4(pid, &status, 0, &u);
  CommandRun r;
  r.wall = t.wall_s();
  r.cpu = double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) + 1e-6 * double(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
  r.ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
  if (r.ok) {
    std::ifstream in(stats);
    const nlohmann::json doc = nlohmann::json::parse(in);
    for (const auto& stage : doc["stages"]) r.pipeline += stage["seconds"].get<double>();
  }
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  std::string source = default_domain();
  double factor = 0.0735;
  int runs = 1;
  bool no_writers = false;
  std::vector<std::string> binaries;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--factor" && i + 1 < argc) factor = std::stod(argv[++i]);
    else if (a == "--hymesh" && i + 1 < argc) binaries.push_back(argv[++i]);
    else if (a == "--runs" && i + 1 < argc) runs = std::stoi(argv[++i]);
    else if (a == "--no-writers") no_writers = true;
    else source = a;
  }
  char dir_template[] = "/tmp/output_bench.XXXXXX";
  if (!mkdtemp(dir_template)) return 1;
  const std::string dir = dir_template;
  int status = 0;
  try {
    const std::string domain = scaled_domain(source, factor, dir);
    std::printf("output_bench: %s, density x %.4g\n", source.c_str(), factor);
    in_process(domain, dir, no_writers);
    for (const std::string& binary : binaries)
      for (int k = 0; k < runs; ++k) {
        const CommandRun r = run_command(binary, domain, dir);
        if (!r.ok) {
          std::printf("%s mesh: failed\n", binary.c_str());
          status = 1;
          continue;
        }
        std::printf("whole command %s mesh DOMAIN -o X.msh --stats X.json:\n", binary.c_str());
        row("total", r.wall, r.cpu);
        row("pipeline (its --stats stage seconds)", r.pipeline, -1);
        row("outside the pipeline (total - pipeline)", r.wall - r.pipeline, -1);
      }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "output_bench: %s\n", e.what());
    status = 1;
  }
  std::filesystem::remove_all(dir);
  return status;
}
