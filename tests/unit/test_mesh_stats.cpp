// mesh_stats and check_mesh (mesh/hybrid_mesh.hpp) against their plain definitions: the triangle
// figures of --stats equal a loop of triangle_quality over every triangle, bit for bit (mesh_stats
// takes the atan2 only where a cosine cannot decide), on triangles at the histogram's bin edges,
// near ties, slivers and degenerate ones; and check_mesh still names the first coincident pair
// (its hash table only says whether there is one).
#include "mesh/hybrid_mesh.hpp"
#include "mesh/quality.hpp"
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>

using namespace hymesh;

namespace {
// The triangle figures of mesh_stats as triangle_quality gives them, triangle by triangle (the
// loop mesh_stats had before it ordered triangles by their cosines).
struct Reference {
  double min_angle = 180, max_angle = 0, mean_radius_ratio = 1;
  std::array<std::size_t, 6> histogram{};
  std::vector<double> zone_min;
};
Reference reference_figures(const HybridMesh& m) {
  Reference r;
  const Histogram bins = make_histogram({}, 0, 60, 6);
  r.zone_min.assign(m.zone_names.size(), 180.0);
  double rr = 0;
  for (size_t k = 0; k < m.triangles.size(); ++k) {
    const auto& t = m.triangles[k];
    const TriangleQuality q = triangle_quality(m.nodes[size_t(t[0])], m.nodes[size_t(t[1])], m.nodes[size_t(t[2])]);
    r.min_angle = std::min(r.min_angle, q.min_angle_deg);
    r.max_angle = std::max(r.max_angle, q.max_angle_deg);
    double& z = r.zone_min[size_t(m.triangle_zone[k])];
    z = std::min(z, q.min_angle_deg);
    ++r.histogram[size_t(bins.bin_of(q.min_angle_deg))];
    rr += q.radius_ratio;
  }
  if (!m.triangles.empty()) r.mean_radius_ratio = rr / double(m.triangles.size());
  return r;
}
}  // namespace

TEST_CASE("mesh_stats' triangle figures are triangle_quality's bit for bit, at bin edges, ties and slivers too",
          "[histogram][quality]") {
  HybridMesh m;
  m.zone_names = {"a", "b", "c", "d"};
  auto add = [&](Vec2 a, Vec2 b, Vec2 c, int zone) {
    const int i = int(m.nodes.size());
    m.nodes.insert(m.nodes.end(), {a, b, c});
    m.triangles.push_back({i, i + 1, i + 2});
    m.triangle_zone.push_back(zone);
  };
  // Isosceles triangles whose apex angle is a bin edge (10 .. 50 degrees) and a few units in the
  // last place off it, rotated and scaled: the bin is decided by triangle_quality's atan2 there.
  for (int edge = 10; edge <= 50; edge += 10)
    for (int ulps = -3; ulps <= 3; ++ulps) {
      double theta = edge * M_PI / 180.0;
      for (int k = 0; k < std::abs(ulps); ++k) theta = std::nextafter(theta, ulps < 0 ? 0.0 : 4.0);
      const double turn = 0.1 * ulps, scale = std::ldexp(1.0, ulps);
      const Vec2 o{ulps * 0.25, edge * 0.5};
      auto at = [&](double angle) { return o + scale * Vec2{std::cos(turn + angle), std::sin(turn + angle)}; };
      add(o, at(0), at(theta), edge % 20 == 0 ? 1 : 0);
    }
  // Random triangles, the smallest angles falling as they come (each a new minimum of its zone,
  // the overall minimum and the maximum on the way), then in random order.
  std::uint64_t seed = 12345;
  auto uniform = [&] {
    seed = seed * 6364136223846793005ULL + 1442695040888963407ULL;
    return double(seed >> 11) * 0x1.0p-53;
  };
  for (int i = 0; i < 400; ++i) {
    const double apex = (60.0 - 0.14 * i) * M_PI / 180.0;
    const Vec2 o{uniform() * 10, uniform() * 10};
    add(o, o + Vec2{1, 0}, o + Vec2{std::cos(apex), std::sin(apex)} * (1 + 1e-10 * i), i % 3);
  }
  for (int i = 0; i < 3000; ++i) add({uniform(), uniform()}, {uniform(), uniform()}, {uniform(), uniform()}, i % 3);
  // Nearly equilateral triangles (the two or three shortest sides within 1e-9 of each other, where
  // triangle_quality compares more than one angle), slivers and degenerate ones (three equal
  // angles, a zero area; coincident corners at the end).
  for (int i = 0; i < 50; ++i) {
    const double e = 1e-10 * (i - 25);
    add({0, 0}, {1, 0}, {0.5 + e, std::sqrt(0.75) + e}, 2);
    add({0, 0}, {1, 0}, {0.5, 1e-4 * std::ldexp(1.0, -i)}, 1);
  }
  add({0, 0}, {1, 1}, {2, 2}, 0);
  // The zone minima: zone 2's smallest angle is in a triangle whose cosine ties another's to
  // rounding (the same triangle, mirrored).
  add({0, 0}, {1, 0}, {0.99, 0.02}, 2);
  add({0, 0}, {0.99, -0.02}, {1, 0}, 2);
  // Zone 3's triangles come after far smaller angles elsewhere: its minimum is no overall one.
  for (double apex : {40.0, 35.0, 45.0, 31.0, 33.0})
    add({0, 0}, {1, 0}, {std::cos(apex * M_PI / 180.0), std::sin(apex * M_PI / 180.0)}, 3);
  add({3, 3}, {3, 3}, {4, 5}, 2);  // last: taken out below

  const Reference want = reference_figures(m);
  const MeshStats got = mesh_stats(m);
  CHECK(got.min_angle_deg == want.min_angle);
  CHECK(got.max_angle_deg == want.max_angle);
  // The coincident corners make a NaN radius ratio, and so the mean, in both.
  CHECK(std::isnan(want.mean_radius_ratio));
  CHECK(std::isnan(got.mean_radius_ratio));
  m.triangles.pop_back(), m.triangle_zone.pop_back();
  CHECK(reference_figures(m).mean_radius_ratio == mesh_stats(m).mean_radius_ratio);
  CHECK(got.min_angle_histogram == want.histogram);
  CHECK(got.zone_min_angle_deg == want.zone_min);
  // Every bin holds some of these triangles, so an edge decided the wrong way would show.
  for (std::size_t c : want.histogram) CHECK(c > 0);
}

TEST_CASE("check_mesh names the first two coincident nodes in (x, y, index) order", "[quality]") {
  // Two triangles of the unit square, valid; then nodes added on top of others.
  HybridMesh m;
  m.nodes = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  m.triangles = {{0, 1, 2}, {0, 2, 3}};
  m.triangle_zone = {0, 0};
  m.zone_names = {"unstructured"};
  for (int i = 0; i < 4; ++i) m.boundary_edges.push_back({i, (i + 1) % 4, 0, 0, 0});
  REQUIRE(check_mesh(m) == "");
  m.nodes.push_back({0.5, 0.5});  // unused, apart from every other node
  CHECK(check_mesh(m) == "");
  m.nodes.push_back({1, 1});
  CHECK(check_mesh(m) == "nodes 2 and 5 coincide");
  m.nodes.push_back({-0.0, 1});  // equal to node 3's (0, 1): -0 == 0, and (0, 1) sorts before (1, 1)
  CHECK(check_mesh(m) == "nodes 3 and 6 coincide");
  m.nodes.resize(5);
  // Many nodes, a pair among them far apart in index.
  for (int i = 0; i < 20000; ++i) m.nodes.push_back({2 + i * 1e-3, -1 - (i % 7) * 0.25});
  CHECK(check_mesh(m) == "");
  m.nodes.push_back(m.nodes[1234]);
  CHECK(check_mesh(m) == "nodes 1234 and " + std::to_string(m.nodes.size() - 1) + " coincide");
}
