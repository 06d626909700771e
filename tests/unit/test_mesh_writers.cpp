// The writers without printf (issue 18, "Writing"): io/number_format.hpp gives printf's exact
// bytes for %.17g, %.9g (every precision), %zu and %d; the files are byte-identical for 1, 2 and
// 3 writer threads; the binary MSH 4.1 file holds exactly the ASCII file's sections, groups,
// nodes and elements (read back here field by field); the small mesh's ASCII bytes are pinned.
#include "io/domain_json.hpp"
#include "io/mesh_writers.hpp"
#include "io/number_format.hpp"
#include "mesh/hybrid_mesh.hpp"
#include "mesh/quality.hpp"
#include "stages/assemble.hpp"
#include "stages/pipeline.hpp"
#include <catch2/catch.hpp>
#include <bit>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <memory>
#include <random>
#include <string>

using namespace hymesh;

namespace {

std::string printf_g(double v, int precision) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", precision, v);
  return buf;
}

std::string ours_g(double v, int precision) {
  char buf[kMaxNumberChars];
  return std::string(buf, format_g(buf, v, precision));
}

HybridMesh small_mesh() {
  HybridMesh m;
  m.nodes = {{0, 0}, {1, 0}, {2, 0}, {0, 1}, {1, 1}, {2, 1.0 / 3}};
  m.quads = {{0, 1, 4, 3}};
  m.quad_zone = {0};
  m.triangles = {{1, 2, 5}, {1, 5, 4}};
  m.triangle_zone = {1, 1};
  m.loop_names = m.boundary_names = {"outer", "slot"};
  m.zone_names = {"ring0", "unstructured"};
  m.boundary_edges = {{0, 1, 0, 0, 0}, {1, 2, 0, 0, 0}, {2, 5, 0, 0, 0}, {5, 4, 1, 0, 1}, {4, 3, 1, 0, 1}, {3, 0, 1, 0, 1}};
  return m;
}

// Reads the binary MSH 4.1 file in order; fails the test at the first unexpected byte.
struct BinaryReader {
  const std::string& s;
  size_t at = 0;
  void expect(const std::string& text) {
    REQUIRE(s.compare(at, text.size(), text) == 0);
    at += text.size();
  }
  template <class T>
  T get() {
    REQUIRE(at + sizeof(T) <= s.size());
    T v;
    std::memcpy(&v, s.data() + at, sizeof v);
    at += sizeof v;
    return v;
  }
};

}  // namespace

TEST_CASE("format_g is printf's %.17g and %.9g byte for byte", "[writers][number-format]") {
  std::mt19937_64 random(18);
  std::vector<double> values = {0.0, -0.0, 1e-6, -1e-6, 1e16, 9.9999999999999995e15, 0.5, 1.5, 2.5, 1e-5, 1e-4,
                                0.1, 0.3, 1, 10, 100, 1e15, 123456789.5, 1234567890123456.75, 5e-324, 1e308,
                                std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
                                std::numeric_limits<double>::quiet_NaN(), 0.9999999995, 99999.999999999995,
                                3.1244847978736548e-15, -0.97492791218182673, 30.005689488483995};
  for (int i = 0; i < 200000; ++i) {
    values.push_back(std::bit_cast<double>(random()));                                     // any double
    values.push_back(std::uniform_real_distribution<double>(-20, 20)(random));             // coordinates
    values.push_back(std::ldexp(double(random() >> 11), int(random() % 140) - 120));       // every scale
    values.push_back(double(random() % (std::uint64_t(1) << 53)) / double(1 << (random() % 8)));  // ties
    const double p10 = std::pow(10.0, int(random() % 30) - 10);
    values.push_back(std::nextafter(p10, random() & 1 ? 0.0 : 1e300));                    // around 10^k
  }
  size_t mismatches = 0;
  for (double v : values)
    for (int precision : {17, 9, int(random() % 17) + 1})
      if (ours_g(v, precision) != printf_g(v, precision) && ++mismatches <= 10)
        FAIL_CHECK("%." << precision << "g of " << printf_g(v, 17) << ": printf " << printf_g(v, precision) << ", ours "
                        << ours_g(v, precision));
  CHECK(mismatches == 0);
  char buf[kMaxNumberChars];
  for (std::uint64_t v : {std::uint64_t(0), std::uint64_t(9), std::uint64_t(10), std::uint64_t(4294967296),
                          std::numeric_limits<std::uint64_t>::max(), std::uint64_t(random())})
    CHECK(std::string(buf, format_u64(buf, v)) == std::to_string(v));
  for (std::int64_t v : {std::int64_t(0), std::int64_t(-1), std::int64_t(-2147483648LL), std::int64_t(2147483647),
                         std::numeric_limits<std::int64_t>::min()})
    CHECK(std::string(buf, format_i64(buf, v)) == std::to_string(v));
}

TEST_CASE("triangle_radius_ratio is triangle_quality's radius ratio bit for bit", "[writers][quality]") {
  std::mt19937_64 random(3);
  std::uniform_real_distribution<double> u(-2, 2);
  for (int i = 0; i < 10000; ++i) {
    const Vec2 a{u(random), u(random)}, b{u(random), u(random)}, c{u(random), u(random)};
    const double want = triangle_quality(a, b, c).radius_ratio, got = triangle_radius_ratio(a, b, c);
    CHECK(std::bit_cast<std::uint64_t>(want) == std::bit_cast<std::uint64_t>(got));
  }
}

TEST_CASE("the small mesh's MSH, VTU and SU2 bytes", "[writers]") {
  const HybridMesh m = small_mesh();
  CHECK(mesh_to_msh41(m) ==
        "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$PhysicalNames\n4\n1 1 \"outer\"\n1 2 \"slot\"\n2 3 \"ring0\"\n"
        "2 4 \"unstructured\"\n$EndPhysicalNames\n$Entities\n0 2 2 0\n1 0 0 0 2 1 0 1 1 0\n2 0 0 0 2 1 0 1 2 0\n"
        "1 0 0 0 2 1 0 1 3 0\n2 0 0 0 2 1 0 1 4 0\n$EndEntities\n$Nodes\n1 6 1 6\n2 1 0 6\n1\n2\n3\n4\n5\n6\n0 0 0\n"
        "1 0 0\n2 0 0\n0 1 0\n1 1 0\n2 0.33333333333333331 0\n$EndNodes\n$Elements\n4 9 1 9\n1 1 1 3\n1 1 2\n2 2 3\n"
        "3 3 6\n1 2 1 3\n4 6 5\n5 5 4\n6 4 1\n2 1 3 1\n7 1 2 5 4\n2 2 2 2\n8 2 3 6\n9 2 6 5\n$EndElements\n");
  const std::string vtu = mesh_to_vtu(m);
  CHECK(vtu.find("<DataArray type=\"Float64\" Name=\"quality\" format=\"ascii\">\n1\n0.529822128\n0.969737152\n") != std::string::npos);
  CHECK(vtu.find("2 0.33333333333333331 0\n</DataArray>") != std::string::npos);
  CHECK(mesh_to_su2(m) ==
        "% hymesh: 2-D hybrid mesh, one marker per boundary name\nNDIME= 2\nNELEM= 3\n9 0 1 4 3 0\n5 1 2 5 1\n"
        "5 1 5 4 2\nNPOIN= 6\n0 0 0\n1 0 1\n2 0 2\n0 1 3\n1 1 4\n2 0.33333333333333331 5\nNMARK= 2\n"
        "MARKER_TAG= outer\nMARKER_ELEMS= 3\n3 0 1\n3 1 2\n3 2 5\nMARKER_TAG= slot\nMARKER_ELEMS= 3\n3 5 4\n3 4 3\n3 3 0\n");
}

TEST_CASE("binary MSH 4.1 holds the ASCII file's groups, nodes and elements", "[writers][binary]") {
  const HybridMesh m = small_mesh();
  const std::string bin = mesh_to_msh41_binary(m);
  BinaryReader r{bin};
  r.expect("$MeshFormat\n4.1 1 8\n");
  CHECK(r.get<int>() == 1);
  r.expect("\n$EndMeshFormat\n$PhysicalNames\n4\n1 1 \"outer\"\n1 2 \"slot\"\n2 3 \"ring0\"\n2 4 \"unstructured\"\n"
           "$EndPhysicalNames\n$Entities\n");
  CHECK(r.get<size_t>() == 0);  // points
  CHECK(r.get<size_t>() == 2);  // curves
  CHECK(r.get<size_t>() == 2);  // surfaces
  CHECK(r.get<size_t>() == 0);  // volumes
  for (int entity = 0; entity < 4; ++entity) {
    CHECK(r.get<int>() == entity % 2 + 1);
    for (double want : {0.0, 0.0, 0.0, 2.0, 1.0, 0.0}) CHECK(r.get<double>() == want);
    CHECK(r.get<size_t>() == 1);
    CHECK(r.get<int>() == entity + 1);  // physical tag
    CHECK(r.get<size_t>() == 0);        // bounding entities
  }
  r.expect("\n$EndEntities\n$Nodes\n");
  for (size_t want : {1, 6, 1, 6}) CHECK(r.get<size_t>() == want);
  for (int want : {2, 1, 0}) CHECK(r.get<int>() == want);
  CHECK(r.get<size_t>() == 6);
  for (size_t i = 1; i <= 6; ++i) CHECK(r.get<size_t>() == i);
  for (Vec2 p : m.nodes) {
    CHECK(r.get<double>() == p.x);
    CHECK(r.get<double>() == p.y);
    CHECK(r.get<double>() == 0.0);
  }
  r.expect("\n$EndNodes\n$Elements\n");
  for (size_t want : {4, 9, 1, 9}) CHECK(r.get<size_t>() == want);
  // The ASCII file's blocks: lines of "outer", of "slot", the quad of ring0, the triangles.
  struct Block {
    int dim, entity, type;
    std::vector<std::vector<size_t>> elements;
  };
  const std::vector<Block> blocks = {{1, 1, 1, {{1, 1, 2}, {2, 2, 3}, {3, 3, 6}}},
                                     {1, 2, 1, {{4, 6, 5}, {5, 5, 4}, {6, 4, 1}}},
                                     {2, 1, 3, {{7, 1, 2, 5, 4}}},
                                     {2, 2, 2, {{8, 2, 3, 6}, {9, 2, 6, 5}}}};
  for (const Block& b : blocks) {
    CHECK(r.get<int>() == b.dim);
    CHECK(r.get<int>() == b.entity);
    CHECK(r.get<int>() == b.type);
    CHECK(r.get<size_t>() == b.elements.size());
    for (const auto& e : b.elements)
      for (size_t want : e) CHECK(r.get<size_t>() == want);
  }
  r.expect("\n$EndElements\n");
  CHECK(r.at == bin.size());
}

TEST_CASE("the writers' bytes do not depend on the number of threads", "[writers][threads]") {
  auto d = std::make_shared<Domain>(read_domain_file(std::string(HYMESH_SOURCE_DIR) + "/lessons/domains/naca0012-8-layers.json"));
  for (DensityTerm& t : d->density.terms) t.h0 *= 0.5, t.growth *= 0.5, t.hmin *= 0.5, t.hmax *= 0.5;
  Pipeline p(d);
  p.run_to_end();
  REQUIRE_FALSE(p.failed());
  const HybridMesh m = assemble_mesh(p.state());
  REQUIRE(m.nodes.size() > 2 * 4096);  // enough for two threads, each at least 4096 items
  REQUIRE(!m.quads.empty());
  std::vector<std::string> one;
  set_mesh_writer_threads(1);
  for (auto* writer : {mesh_to_msh41, mesh_to_msh41_binary, mesh_to_vtu, mesh_to_su2}) one.push_back(writer(m));
  for (int threads : {2, 3}) {
    set_mesh_writer_threads(threads);
    size_t k = 0;
    for (auto* writer : {mesh_to_msh41, mesh_to_msh41_binary, mesh_to_vtu, mesh_to_su2}) CHECK(writer(m) == one[k++]);
  }
  set_mesh_writer_threads(0);
}
