// Gmsh MSH 4.1 and VTK .vtu writers (see mesh_writers.hpp). MSH 4.1 layout: $MeshFormat,
// $PhysicalNames, $Entities (one curve entity per boundary name, one surface entity per zone),
// $Nodes (one block in the first surface entity: element connectivity uses global node tags),
// $Elements (line blocks per boundary name, triangle and quad blocks per zone). SU2 native: NDIME,
// NELEM (quads then triangles, the order of .vtu), NPOIN, NMARK with one marker of line elements
// per boundary name.
// A file is assembled as a list of byte pieces: headers appended to the current piece, and each
// long list (nodes, elements, cell data) formatted by up to mesh_writer_threads() threads, each
// into its own piece over a fixed range of the list, with io/number_format.hpp (printf's exact
// bytes, without printf). The pieces are written in order, so the bytes do not depend on the
// number of threads.
#include "io/mesh_writers.hpp"
#include "io/atomic_file.hpp"
#include "io/names.hpp"
#include "io/number_format.hpp"
#include "io/svg.hpp"
#include "scene/camera.hpp"
#include "scene/scene.hpp"
#include "mesh/quality.hpp"
#include <algorithm>
#include <atomic>
#include <cctype>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <thread>

namespace hymesh {

namespace {

std::atomic<int> g_threads{0};

int thread_count(size_t items) {
  constexpr size_t kMinItemsPerThread = 4096;
  int n = g_threads.load();
  if (n <= 0) n = int(std::min(4u, std::max(1u, std::thread::hardware_concurrency())));
  return int(std::clamp<size_t>(items / kMinItemsPerThread, 1, size_t(n)));
}

// One piece of the output: an uninitialised buffer filled through a pointer.
struct Piece {
  std::unique_ptr<char[]> data;
  size_t size = 0, capacity = 0;
};

class Pieces {
 public:
  // Room for n more bytes in the current piece; commit(end) after writing them.
  char* reserve(size_t n) {
    if (parts_.empty() || parts_.back().capacity - parts_.back().size < n) grow(n);
    return parts_.back().data.get() + parts_.back().size;
  }
  void commit(char* end) { parts_.back().size = size_t(end - parts_.back().data.get()); }
  void put(std::string_view s) {
    char* p = reserve(s.size());
    std::memcpy(p, s.data(), s.size());
    commit(p + s.size());
  }
  Pieces& operator<<(std::string_view s) { return put(s), *this; }
  Pieces& operator<<(size_t v) {
    char* p = reserve(kMaxNumberChars);
    commit(format_u64(p, v));
    return *this;
  }
  Pieces& operator<<(double v) {
    char* p = reserve(kMaxNumberChars);
    commit(format_g17(p, v));
    return *this;
  }
  template <class T>
  void raw(const T& v) {
    char* p = reserve(sizeof v);
    std::memcpy(p, &v, sizeof v);
    commit(p + sizeof v);
  }

  // item(out, i) writes item i (at most bound bytes) at out and returns the end, for i in
  // [0, count); ranges of items go to threads, each into a piece of its own.
  template <class Item>
  void each(size_t count, size_t bound, const Item& item) {
    if (count == 0) return;
    const int threads = thread_count(count);
    const size_t first = parts_.size();
    for (int t = 0; t < threads; ++t) {
      Piece piece;
      const size_t n = count * size_t(t + 1) / size_t(threads) - count * size_t(t) / size_t(threads);
      piece.capacity = n * bound;
      piece.data = std::make_unique_for_overwrite<char[]>(piece.capacity);
      parts_.push_back(std::move(piece));
    }
    auto run = [&](int t) {
      Piece& piece = parts_[first + size_t(t)];
      char* p = piece.data.get();
      for (size_t i = count * size_t(t) / size_t(threads), end = count * size_t(t + 1) / size_t(threads); i < end; ++i)
        p = item(p, i);
      piece.size = size_t(p - piece.data.get());
    };
    std::vector<std::thread> pool;
    for (int t = 1; t < threads; ++t) pool.emplace_back(run, t);
    run(0);
    for (std::thread& th : pool) th.join();
    parts_.emplace_back();  // later text goes to a new piece
  }

  std::string str() const {
    std::string out;
    size_t total = 0;
    for (const Piece& p : parts_) total += p.size;
    out.reserve(total);
    for (const Piece& p : parts_) out.append(p.data.get(), p.size);
    return out;
  }
  void write_to(AtomicOutput& file) const {
    for (const Piece& p : parts_) file.write({p.data.get(), p.size});
  }

 private:
  void grow(size_t n) {
    if (!parts_.empty() && parts_.back().size == 0) parts_.pop_back();
    Piece piece;
    piece.capacity = std::max<size_t>(n, 1 << 16);
    piece.data = std::make_unique_for_overwrite<char[]>(piece.capacity);
    parts_.push_back(std::move(piece));
  }
  std::vector<Piece> parts_;
};

inline char* put(char* p, char c) {
  *p = c;
  return p + 1;
}
inline char* put_u(char* p, size_t v, char after) { return put(format_u64(p, v), after); }
inline char* put_i(char* p, int v, char after) { return put(format_i64(p, v), after); }
inline char* put_g(char* p, double v, char after) { return put(format_g17(p, v), after); }

// Line bounds: a number is at most kMaxNumberChars bytes, plus its separator.
constexpr size_t kNumber = kMaxNumberChars + 1;

BBox mesh_box(const HybridMesh& m) {
  BBox b;
  for (Vec2 p : m.nodes) b.add(p);
  return b;
}

// The elements of each group in their order: order[start[g] .. start[g + 1]) (a stable counting
// sort by group).
struct Grouped {
  std::vector<size_t> start;
  std::vector<std::uint32_t> order;
  size_t size(size_t g) const { return start[g + 1] - start[g]; }
};
template <class GroupOf>
Grouped group_by(size_t count, size_t groups, const GroupOf& group_of) {
  Grouped g;
  g.start.assign(groups + 1, 0);
  for (size_t i = 0; i < count; ++i) ++g.start[size_t(group_of(i)) + 1];
  for (size_t k = 1; k <= groups; ++k) g.start[k] += g.start[k - 1];
  g.order.resize(count);
  std::vector<size_t> at(g.start.begin(), g.start.end() - 1);
  for (size_t i = 0; i < count; ++i) g.order[at[size_t(group_of(i))]++] = std::uint32_t(i);
  return g;
}

// The blocks of MSH $Elements: lines per boundary name, then triangles and quads per zone.
struct MshBlocks {
  Grouped lines, tris, quads;
  size_t count = 0, total = 0;
};
MshBlocks msh_blocks(const HybridMesh& m) {
  MshBlocks b;
  const size_t nloops = m.boundary_names.size(), nzones = m.zone_names.size();
  b.lines = group_by(m.boundary_edges.size(), nloops, [&](size_t e) { return m.boundary_edges[e].boundary; });
  b.tris = group_by(m.triangles.size(), nzones, [&](size_t t) { return m.triangle_zone[t]; });
  b.quads = group_by(m.quads.size(), nzones, [&](size_t q) { return m.quad_zone[q]; });
  for (size_t l = 0; l < nloops; ++l) b.count += b.lines.size(l) != 0;
  for (size_t z = 0; z < nzones; ++z) b.count += (b.tris.size(z) != 0) + (b.quads.size(z) != 0);
  b.total = m.boundary_edges.size() + m.triangles.size() + m.quads.size();
  return b;
}

void msh_header(Pieces& out, const HybridMesh& m, bool binary) {
  out << (binary ? "$MeshFormat\n4.1 1 8\n" : "$MeshFormat\n4.1 0 8\n");
  if (binary) {
    out.raw(int(1));
    out << "\n";
  }
  out << "$EndMeshFormat\n";
  const size_t nloops = m.boundary_names.size(), nzones = m.zone_names.size();
  out << "$PhysicalNames\n" << (nloops + nzones) << "\n";
  for (size_t l = 0; l < nloops; ++l) out << "1 " << (l + 1) << " " << msh_quoted_name(m.boundary_names[l]) << "\n";
  for (size_t z = 0; z < nzones; ++z) out << "2 " << (nloops + z + 1) << " " << msh_quoted_name(m.zone_names[z]) << "\n";
  out << "$EndPhysicalNames\n";
}

Pieces msh41(const HybridMesh& m) {
  Pieces out;
  msh_header(out, m, false);
  const size_t nloops = m.boundary_names.size(), nzones = m.zone_names.size();
  const BBox box = mesh_box(m);
  out << "$Entities\n0 " << nloops << " " << nzones << " 0\n";
  auto entity = [&](size_t tag, size_t physical) {
    out << tag << " " << box.lo.x << " " << box.lo.y << " 0 " << box.hi.x << " " << box.hi.y << " 0 1 " << physical << " 0\n";
  };
  for (size_t l = 0; l < nloops; ++l) entity(l + 1, l + 1);
  for (size_t z = 0; z < nzones; ++z) entity(z + 1, nloops + z + 1);
  out << "$EndEntities\n";

  const size_t nn = m.nodes.size();
  out << "$Nodes\n1 " << nn << " 1 " << nn << "\n2 1 0 " << nn << "\n";
  out.each(nn, kNumber, [](char* p, size_t i) { return put_u(p, i + 1, '\n'); });
  out.each(nn, 3 * kNumber, [&](char* p, size_t i) {
    p = put_g(p, m.nodes[i].x, ' ');
    p = put_g(p, m.nodes[i].y, ' ');
    return put(put(p, '0'), '\n');
  });
  out << "$EndNodes\n";

  const MshBlocks b = msh_blocks(m);
  out << "$Elements\n" << b.count << " " << b.total << " 1 " << b.total << "\n";
  size_t tag = 1;
  for (size_t l = 0; l < nloops; ++l) {
    const size_t n = b.lines.size(l), first = tag, from = b.lines.start[l];
    if (n == 0) continue;
    out << "1 " << (l + 1) << " 1 " << n << "\n";
    out.each(n, 3 * kNumber, [&](char* p, size_t i) {
      const BoundaryEdge& e = m.boundary_edges[b.lines.order[from + i]];
      return put_i(put_i(put_u(p, first + i, ' '), e.a + 1, ' '), e.b + 1, '\n');
    });
    tag += n;
  }
  for (size_t z = 0; z < nzones; ++z) {
    if (const size_t n = b.tris.size(z), first = tag, from = b.tris.start[z]; n) {
      out << "2 " << (z + 1) << " 2 " << n << "\n";
      out.each(n, 4 * kNumber, [&](char* p, size_t i) {
        const auto& v = m.triangles[b.tris.order[from + i]];
        return put_i(put_i(put_i(put_u(p, first + i, ' '), v[0] + 1, ' '), v[1] + 1, ' '), v[2] + 1, '\n');
      });
      tag += n;
    }
    if (const size_t n = b.quads.size(z), first = tag, from = b.quads.start[z]; n) {
      out << "2 " << (z + 1) << " 3 " << n << "\n";
      out.each(n, 5 * kNumber, [&](char* p, size_t i) {
        const auto& v = m.quads[b.quads.order[from + i]];
        p = put_i(put_i(put_u(p, first + i, ' '), v[0] + 1, ' '), v[1] + 1, ' ');
        return put_i(put_i(p, v[2] + 1, ' '), v[3] + 1, '\n');
      });
      tag += n;
    }
  }
  out << "$EndElements\n";
  return out;
}

// Binary MSH 4.1 (file-type 1, data-size 8): the same sections and blocks as msh41 with the
// numbers in native byte order: int for entity and physical tags, dimensions and element types,
// 8-byte unsigned (data-size 8; std::uint64_t, not size_t, so that the wasm32 build with its
// 4-byte size_t writes the same bytes) for counts and node and element tags, double for coordinates.
Pieces msh41_binary(const HybridMesh& m) {
  static_assert(sizeof(int) == 4 && sizeof(double) == 8);
  using u64 = std::uint64_t;
  Pieces out;
  msh_header(out, m, true);
  const size_t nloops = m.boundary_names.size(), nzones = m.zone_names.size();
  const BBox box = mesh_box(m);
  out << "$Entities\n";
  for (u64 n : {u64(0), u64(nloops), u64(nzones), u64(0)}) out.raw(n);
  auto entity = [&](size_t tag, size_t physical) {
    out.raw(int(tag));
    for (double v : {box.lo.x, box.lo.y, 0.0, box.hi.x, box.hi.y, 0.0}) out.raw(v);
    out.raw(u64(1));
    out.raw(int(physical));
    out.raw(u64(0));  // no bounding entities
  };
  for (size_t l = 0; l < nloops; ++l) entity(l + 1, l + 1);
  for (size_t z = 0; z < nzones; ++z) entity(z + 1, nloops + z + 1);
  out << "\n$EndEntities\n";

  const size_t nn = m.nodes.size();
  out << "$Nodes\n";
  for (u64 n : {u64(1), u64(nn), u64(1), u64(nn)}) out.raw(n);
  for (int v : {2, 1, 0}) out.raw(v);
  out.raw(u64(nn));
  out.each(nn, 8, [](char* p, size_t i) {
    const u64 t = i + 1;
    std::memcpy(p, &t, 8);
    return p + 8;
  });
  out.each(nn, 24, [&](char* p, size_t i) {
    const double xyz[3] = {m.nodes[i].x, m.nodes[i].y, 0.0};
    std::memcpy(p, xyz, 24);
    return p + 24;
  });
  out << "\n$EndNodes\n";

  const MshBlocks b = msh_blocks(m);
  out << "$Elements\n";
  for (u64 n : {u64(b.count), u64(b.total), u64(1), u64(b.total)}) out.raw(n);
  size_t tag = 1;
  auto block = [&](int dim, size_t entity_tag, int type, size_t n) {
    for (int v : {dim, int(entity_tag), type}) out.raw(v);
    out.raw(u64(n));
  };
  for (size_t l = 0; l < nloops; ++l) {
    const size_t n = b.lines.size(l), first = tag, from = b.lines.start[l];
    if (n == 0) continue;
    block(1, l + 1, 1, n);
    out.each(n, 24, [&](char* p, size_t i) {
      const BoundaryEdge& e = m.boundary_edges[b.lines.order[from + i]];
      const u64 v[3] = {first + i, u64(e.a) + 1, u64(e.b) + 1};
      std::memcpy(p, v, 24);
      return p + 24;
    });
    tag += n;
  }
  for (size_t z = 0; z < nzones; ++z) {
    if (const size_t n = b.tris.size(z), first = tag, from = b.tris.start[z]; n) {
      block(2, z + 1, 2, n);
      out.each(n, 32, [&](char* p, size_t i) {
        const auto& t = m.triangles[b.tris.order[from + i]];
        const u64 v[4] = {first + i, u64(t[0]) + 1, u64(t[1]) + 1, u64(t[2]) + 1};
        std::memcpy(p, v, 32);
        return p + 32;
      });
      tag += n;
    }
    if (const size_t n = b.quads.size(z), first = tag, from = b.quads.start[z]; n) {
      block(2, z + 1, 3, n);
      out.each(n, 40, [&](char* p, size_t i) {
        const auto& q = m.quads[b.quads.order[from + i]];
        const u64 v[5] = {first + i, u64(q[0]) + 1, u64(q[1]) + 1, u64(q[2]) + 1, u64(q[3]) + 1};
        std::memcpy(p, v, 40);
        return p + 40;
      });
      tag += n;
    }
  }
  out << "\n$EndElements\n";
  return out;
}

Pieces vtu(const HybridMesh& m) {
  const size_t nq = m.quads.size(), nt = m.triangles.size(), ncells = nq + nt;
  Pieces out;
  out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
         "<UnstructuredGrid>\n<Piece NumberOfPoints=\"" << m.nodes.size() << "\" NumberOfCells=\"" << ncells << "\">\n";
  out << "<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  out.each(m.nodes.size(), 3 * kNumber, [&](char* p, size_t i) {
    p = put_g(p, m.nodes[i].x, ' ');
    p = put_g(p, m.nodes[i].y, ' ');
    return put(put(p, '0'), '\n');
  });
  out << "</DataArray>\n</Points>\n<Cells>\n<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  out.each(nq, 4 * kNumber, [&](char* p, size_t i) {
    const auto& q = m.quads[i];
    return put_i(put_i(put_i(put_i(p, q[0], ' '), q[1], ' '), q[2], ' '), q[3], '\n');
  });
  out.each(nt, 3 * kNumber, [&](char* p, size_t i) {
    const auto& t = m.triangles[i];
    return put_i(put_i(put_i(p, t[0], ' '), t[1], ' '), t[2], '\n');
  });
  out << "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  out.each(nq, kNumber, [](char* p, size_t i) { return put_u(p, 4 * (i + 1), '\n'); });
  out.each(nt, kNumber, [&](char* p, size_t i) { return put_u(p, 4 * nq + 3 * (i + 1), '\n'); });
  out << "</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
  out.each(nq, 2, [](char* p, size_t) { return put(put(p, '9'), '\n'); });
  out.each(nt, 2, [](char* p, size_t) { return put(put(p, '5'), '\n'); });
  out << "</DataArray>\n</Cells>\n<CellData Scalars=\"zone\">\n<DataArray type=\"Int32\" Name=\"zone\" format=\"ascii\">\n";
  out.each(nq, kNumber, [&](char* p, size_t i) { return put_i(p, m.quad_zone[i], '\n'); });
  out.each(nt, kNumber, [&](char* p, size_t i) { return put_i(p, m.triangle_zone[i], '\n'); });
  out << "</DataArray>\n<DataArray type=\"Float64\" Name=\"quality\" format=\"ascii\">\n";
  const auto& n = m.nodes;
  out.each(nq, kNumber, [&](char* p, size_t i) {
    const auto& q = m.quads[i];
    const double j = quad_quality(n[size_t(q[0])], n[size_t(q[1])], n[size_t(q[2])], n[size_t(q[3])], 1).scaled_jacobian;
    return put(format_g(p, j, 9), '\n');
  });
  out.each(nt, kNumber, [&](char* p, size_t i) {
    const auto& t = m.triangles[i];
    return put(format_g(p, triangle_radius_ratio(n[size_t(t[0])], n[size_t(t[1])], n[size_t(t[2])]), 9), '\n');
  });
  out << "</DataArray>\n</CellData>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
  return out;
}

Pieces su2(const HybridMesh& m) {
  // SU2 element types (VTK numbering): 3 line, 5 triangle, 9 quadrilateral; indices from 0.
  const size_t nq = m.quads.size(), nt = m.triangles.size();
  Pieces out;
  out << "% hymesh: 2-D hybrid mesh, one marker per boundary name\nNDIME= 2\nNELEM= " << (nq + nt) << "\n";
  out.each(nq, 6 * kNumber, [&](char* p, size_t i) {
    const auto& q = m.quads[i];
    p = put_i(put_i(put_i(put_i(put(put(p, '9'), ' '), q[0], ' '), q[1], ' '), q[2], ' '), q[3], ' ');
    return put_u(p, i, '\n');
  });
  out.each(nt, 5 * kNumber, [&](char* p, size_t i) {
    const auto& t = m.triangles[i];
    p = put_i(put_i(put_i(put(put(p, '5'), ' '), t[0], ' '), t[1], ' '), t[2], ' ');
    return put_u(p, nq + i, '\n');
  });
  out << "NPOIN= " << m.nodes.size() << "\n";
  out.each(m.nodes.size(), 3 * kNumber, [&](char* p, size_t i) {
    return put_u(put_g(put_g(p, m.nodes[i].x, ' '), m.nodes[i].y, ' '), i, '\n');
  });
  const std::vector<std::string> tags = su2_marker_tags(m.boundary_names);
  const Grouped edges = group_by(m.boundary_edges.size(), tags.size(), [&](size_t e) { return m.boundary_edges[e].boundary; });
  size_t markers = 0;
  for (size_t l = 0; l < tags.size(); ++l) markers += edges.size(l) != 0;
  out << "NMARK= " << markers << "\n";
  for (size_t l = 0; l < tags.size(); ++l) {
    if (edges.size(l) == 0) continue;
    out << "MARKER_TAG= " << tags[l] << "\nMARKER_ELEMS= " << edges.size(l) << "\n";
    const size_t from = edges.start[l];
    out.each(edges.size(l), 3 * kNumber, [&](char* p, size_t i) {
      const BoundaryEdge& e = m.boundary_edges[edges.order[from + i]];
      return put_i(put_i(put(put(p, '3'), ' '), e.a, ' '), e.b, '\n');
    });
  }
  return out;
}

void write_pieces(const std::string& path, const Pieces& pieces) {
  AtomicOutput file(path);
  pieces.write_to(file);
  file.commit();
}

}  // namespace

void set_mesh_writer_threads(int threads) { g_threads.store(threads); }

std::string mesh_to_msh41(const HybridMesh& m) { return msh41(m).str(); }
std::string mesh_to_msh41_binary(const HybridMesh& m) { return msh41_binary(m).str(); }
std::string mesh_to_vtu(const HybridMesh& m) { return vtu(m).str(); }
std::string mesh_to_su2(const HybridMesh& m) { return su2(m).str(); }

std::vector<std::string> su2_marker_tags(const std::vector<std::string>& boundary_names) {
  std::vector<std::string> tags;
  for (const std::string& name : boundary_names) {
    std::string tag;
    for (unsigned char c : name)
      tag += std::isalnum(c) || c == '_' || c == '-' || c == '.' ? char(c) : '_';
    if (tag.empty()) tag = "loop";
    const std::string base = tag;
    for (int k = 2; std::find(tags.begin(), tags.end(), tag) != tags.end(); ++k) tag = base + "_" + std::to_string(k);
    tags.push_back(tag);
  }
  return tags;
}

void write_mesh_file(const HybridMesh& m, const std::string& path, const MeshFileOptions& options) {
  std::string ext = std::filesystem::path(path).extension().string();
  if (options.binary && ext != ".msh")
    throw std::invalid_argument(path + ": binary output is MSH 4.1 only (-o FILE.msh), not '" + ext + "'");
  if (ext == ".msh") return write_pieces(path, options.binary ? msh41_binary(m) : msh41(m));
  if (ext == ".vtu") return write_pieces(path, vtu(m));
  if (ext == ".su2") return write_pieces(path, su2(m));
  if (ext == ".svg") {
    SceneBuilder b;
    for (size_t q = 0; q < m.quads.size(); ++q) {
      const auto& v = m.quads[q];
      b.quad(m.nodes[size_t(v[0])], m.nodes[size_t(v[1])], m.nodes[size_t(v[2])], m.nodes[size_t(v[3])], Role::Quad);
    }
    for (const auto& t : m.triangles) b.triangle(m.nodes[size_t(t[0])], m.nodes[size_t(t[1])], m.nodes[size_t(t[2])], Role::Triangle);
    for (const BoundaryEdge& e : m.boundary_edges) b.segment(m.nodes[size_t(e.a)], m.nodes[size_t(e.b)], Role::Boundary);
    Scene s = std::move(b).build();
    return write_file_atomically(path, scene_to_svg(s, Camera::fit(mesh_box(m), 1600, 1200), light_palette()));
  }
  throw std::invalid_argument(path + ": unknown mesh format '" + ext + "' (expected .msh, .vtu, .su2 or .svg)");
}

}  // namespace hymesh
