// Rings with columns normal to the wall ("columns": "normal", structured/normal_columns.hpp):
// the columns of a square (fans at its four corners, first-layer triangles there), the
// per-column thickness cap, and whole meshes round blunt and sharp trailing edges written to
// MSH 4.1 and read back, where the first-layer height above the wall, the quads' scaled
// Jacobian and the triangles' smallest angle are measured; then the input errors.
#include "geometry/polygon.hpp"
#include "io/domain_json.hpp"
#include "io/input_error.hpp"
#include "io/mesh_writers.hpp"
#include "mesh/hybrid_mesh.hpp"
#include "mesh/quality.hpp"
#include "stages/assemble.hpp"
#include "stages/pipeline.hpp"
#include "stages/structured_zones.hpp"
#include "structured/normal_columns.hpp"
#include <catch2/catch.hpp>
#include <map>
#include <set>
#include <sstream>

using namespace hymesh;
using nlohmann::json;

static const std::string kSrc = HYMESH_SOURCE_DIR;

static double polyline_distance(const std::vector<Vec2>& loop, Vec2 p) {
  double best = INFINITY;
  for (size_t e = 0; e < loop.size(); ++e) best = std::min(best, point_segment_distance(p, loop[e], loop[(e + 1) % loop.size()]));
  return best;
}

// A clockwise square hole of side 1 with `per_side` edges a side.
static std::vector<Vec2> square(int per_side) {
  std::vector<Vec2> p;
  const Vec2 corners[4] = {{0, 0}, {0, 1}, {1, 1}, {1, 0}};
  for (int c = 0; c < 4; ++c)
    for (int k = 0; k < per_side; ++k) p.push_back(corners[c] + (corners[(c + 1) % 4] - corners[c]) * (double(k) / per_side));
  return p;
}

TEST_CASE("normal columns: wall heights are h1 (r^j - 1)/(r - 1)", "[normal-columns]") {
  NormalColumnSpec spec;
  spec.layers = 4, spec.first_height = 0.01, spec.ratio = 1.5;
  const std::vector<double> d = wall_heights(spec);
  REQUIRE(d.size() == 5);
  for (int j = 0; j <= 4; ++j) CHECK(d[size_t(j)] == Approx(0.01 * (std::pow(1.5, j) - 1) / 0.5).margin(1e-15));
  spec.kind = LayerKind::Uniform;
  CHECK_THROWS_AS(wall_heights(spec), std::invalid_argument);  // uniform needs a thickness
  spec.thickness = 0.2;
  CHECK(wall_heights(spec)[1] == Approx(0.05));
}

TEST_CASE("normal columns: a square gets a fan at each corner, triangles there, exact first height", "[normal-columns]") {
  NormalColumnSpec spec;
  spec.layers = 5, spec.first_height = 0.02, spec.ratio = 1.2;
  const std::vector<Vec2> sq = square(4);
  const NormalColumns c = make_normal_columns(sq, spec);
  CHECK(c.fan_corners == std::vector<int>{0, 4, 8, 12});
  // 90 degrees in 30-degree sectors: 4 columns from each corner, one from each other point.
  CHECK(c.columns() == 4 * 4 + 12);
  const StructuredGrid g = build_grid(c);
  CHECK(find_folded_cells(g).empty());
  int triangles = 0;
  for (int i = 0; i < g.ni; ++i) triangles += g.collapsed(i, 0);
  CHECK(triangles == 12);
  for (int i = 0; i < g.ni; ++i) {
    CHECK(g.node(i, 0) == sq[size_t(c.point[size_t(i)])]);
    CHECK(polyline_distance(sq, g.node(i, 1)) == Approx(0.02).epsilon(1e-9));
  }
  // The fan's columns turn from one edge's normal to the next: the corner (0, 0) of a clockwise
  // loop is left by the edge going up (normal -x) and entered from the edge going left (normal -y).
  CHECK(c.direction[0].x == Approx(0).margin(1e-12));
  CHECK(c.direction[0].y == Approx(-1));
  CHECK(c.direction[3].x == Approx(-1));  // 90 degrees, 3 sectors: the edges (0.25) are longer than the arc
  CHECK(grid_quality(g).scaled_jacobian.min > 0.9);
}

TEST_CASE("normal columns: a thick fan halves its sectors layer by layer, no sliver at the corner", "[normal-columns]") {
  // 90-degree corners, edges 1/16 long, a ring 0.5 thick: the outer row needs ceil(pi/4 / (1/16))
  // = 13 sectors; the corner gets 4 (22.5 degrees), halved twice on the way out (16 outer).
  NormalColumnSpec spec;
  spec.kind = LayerKind::Uniform, spec.layers = 8, spec.thickness = 0.5;
  const std::vector<Vec2> sq = square(16);
  const NormalColumns c = make_normal_columns(sq, spec);
  const StructuredGrid g = build_grid(c);
  REQUIRE(c.fan_corners.size() == 4);
  CHECK(c.columns() == 4 * 17 + 60);
  CHECK(find_folded_cells(g).empty());
  for (int corner = 0; corner < 4; ++corner) {
    int at_corner = 0, born = 0;
    for (int i = 0; i < g.ni; ++i)
      if (c.point[size_t(i)] == 16 * corner) at_corner += c.shared[size_t(i)] == 1, born += c.shared[size_t(i)] >= 2;
    CHECK(at_corner == 4);
    CHECK(born == 12);
  }
  // Per fan: 4 triangles at the corner, then 3 per sector halved (4, then 8).
  CHECK(g.cell_counts().triangles == 4 * (4 + 3 * 4 + 3 * 8));
  // Every triangle of the ring (through the mesh, as written) keeps 10 degrees or more, and the
  // outer row is spaced no wider than the wall.
  double worst = 180, widest = 0;
  for (int j = 0; j < g.nk; ++j)
    for (int i = 0; i < g.ni; ++i) {
      const auto q = g.cell(i, j);
      switch (g.cell_kind(i, j)) {
        case StructuredGrid::CellKind::Triangle: worst = std::min(worst, triangle_quality(q[0], q[2], q[3]).min_angle_deg); break;
        case StructuredGrid::CellKind::Pair:
          worst = std::min({worst, triangle_quality(q[0], q[1], q[3]).min_angle_deg, triangle_quality(q[1], q[2], q[3]).min_angle_deg});
          break;
        default: break;
      }
    }
  for (int i = 0; i < g.ni; ++i) widest = std::max(widest, dist(g.node(i, g.nk), g.node(i + 1, g.nk)));
  CHECK(worst >= 10.0);
  CHECK(widest <= 1.0 / 16 * 1.0001);
  CHECK(grid_quality(g).scaled_jacobian.min > 0.9);
}

TEST_CASE("normal columns: a concave corner keeps the first height (the column is lengthened)", "[normal-columns]") {
  // An L-shaped hole, clockwise: its inner corner at (1, 1) is concave seen from outside.
  std::vector<Vec2> l = {{0, 0}, {0, 2}, {1, 2}, {1, 1}, {2, 1}, {2, 0}};
  std::vector<Vec2> fine;
  for (size_t k = 0; k < l.size(); ++k)
    for (int s = 0; s < 8; ++s) fine.push_back(l[k] + (l[(k + 1) % l.size()] - l[k]) * (s / 8.0));
  NormalColumnSpec spec;
  spec.layers = 6, spec.first_height = 0.01, spec.ratio = 1.2;
  const NormalColumns c = make_normal_columns(fine, spec);
  const StructuredGrid g = build_grid(c);
  CHECK(find_folded_cells(g).empty());
  for (int i = 0; i < g.ni; ++i) CHECK(polyline_distance(fine, g.node(i, 1)) == Approx(0.01).epsilon(0.01));
  CHECK(c.fan_corners.size() == 5);  // every corner but the concave one
}

TEST_CASE("normal columns: a capped column keeps its first height and solves its ratio", "[normal-columns]") {
  NormalColumnSpec spec;
  spec.layers = 5, spec.first_height = 0.01, spec.ratio = 1.3;
  const std::vector<Vec2> sq = square(4);
  const double full = wall_heights(spec).back();
  std::vector<double> cap(sq.size(), 1.0);
  cap[2] = 0.8 * full;   // above 5 h1: a ratio below 1.3 that still grows
  cap[6] = 0.04;         // below 5 h1: uniform layers of cap / 5
  const NormalColumns c = make_normal_columns(sq, spec, &cap);
  for (int i = 0; i < c.columns(); ++i) {
    const std::vector<double>& d = c.heights[size_t(i)];
    const int p = c.point[size_t(i)];
    if (p == 2) {
      CHECK(c.capped[size_t(i)]);
      CHECK(d[1] == Approx(0.01).epsilon(1e-12));
      CHECK(d.back() == Approx(0.8 * full).epsilon(1e-12));
      CHECK((d[2] - d[1]) / d[1] > 1.0);
      CHECK((d[2] - d[1]) / d[1] < 1.3);
    } else if (p == 6) {
      CHECK(d[1] == Approx(0.008));
      CHECK(d.back() == Approx(0.04));
    } else {
      CHECK_FALSE(c.capped[size_t(i)]);
      CHECK(d.back() == Approx(full));
    }
  }
}

// ---- whole meshes, written and read back ----

struct ReadMesh {
  std::map<long, Vec2> nodes;
  std::vector<std::vector<long>> quads, triangles;  // triangles of the ring zones and of the unstructured zone
  std::vector<bool> triangle_in_ring;
  std::vector<std::array<long, 2>> wall;  // the edges of the physical curve "airfoil"
};

// A small reader of the ASCII MSH 4.1 hymesh writes: physical names, entities (their physical
// tag), nodes and elements (lines, triangles, quads).
static ReadMesh read_msh41(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  std::map<int, std::string> physical;                // (dim 1 or 2) tag -> name
  std::map<std::pair<int, int>, int> entity_physical;  // (dim, entity) -> physical tag
  ReadMesh m;
  while (std::getline(in, line)) {
    if (line == "$PhysicalNames") {
      int n;
      in >> n;
      for (int k = 0; k < n; ++k) {
        int dim, tag;
        std::string name;
        in >> dim >> tag >> name;
        physical[tag] = name.substr(1, name.size() - 2);
      }
    } else if (line == "$Entities") {
      int np, nc, ns, nv;
      in >> np >> nc >> ns >> nv;
      std::getline(in, line);
      for (int k = 0; k < np; ++k) std::getline(in, line);
      for (int dim = 1; dim <= 2; ++dim)
        for (int k = 0; k < (dim == 1 ? nc : ns); ++k) {
          std::getline(in, line);
          std::istringstream e(line);
          int tag, nphys, ptag = -1;
          double box;
          e >> tag;
          for (int b = 0; b < 6; ++b) e >> box;
          e >> nphys;
          if (nphys > 0) e >> ptag;
          entity_physical[{dim, tag}] = ptag;
        }
    } else if (line == "$Nodes") {
      size_t blocks, total, lo, hi;
      in >> blocks >> total >> lo >> hi;
      for (size_t b = 0; b < blocks; ++b) {
        int dim, tag, param;
        size_t n;
        in >> dim >> tag >> param >> n;
        std::vector<long> ids(n);
        for (long& id : ids) in >> id;
        for (long id : ids) {
          double x, y, z;
          in >> x >> y >> z;
          m.nodes[id] = {x, y};
        }
      }
    } else if (line == "$Elements") {
      size_t blocks, total, lo, hi;
      in >> blocks >> total >> lo >> hi;
      for (size_t b = 0; b < blocks; ++b) {
        int dim, tag, type;
        size_t n;
        in >> dim >> tag >> type >> n;
        const int count = type == 1 ? 2 : type == 2 ? 3 : 4;
        const std::string name = physical[entity_physical[{dim, tag}]];
        for (size_t k = 0; k < n; ++k) {
          long id;
          in >> id;
          std::vector<long> v(static_cast<size_t>(count));
          for (long& x : v) in >> x;
          if (type == 1 && name == "airfoil") m.wall.push_back({v[0], v[1]});
          if (type == 3) m.quads.push_back(v);
          if (type == 2) m.triangles.push_back(v), m.triangle_in_ring.push_back(name != "unstructured");
        }
      }
    }
  }
  return m;
}

struct Measured {
  double worst_first_height_error = INFINITY;  // max |d / h1 - 1| over the first-layer nodes
  size_t first_layer_nodes = 0;
  double min_scaled_jacobian = INFINITY;
  double min_unstructured_angle = INFINITY;
  size_t ring_triangles = 0;
  double min_ring_angle = INFINITY;  // the fans' triangles
};

static Measured measure(const ReadMesh& m, double h1) {
  Measured r;
  std::set<long> wall;
  for (auto e : m.wall) wall.insert(e[0]), wall.insert(e[1]);
  std::set<long> first;
  auto visit = [&](const std::vector<long>& c) {
    for (size_t k = 0; k < c.size(); ++k) {
      const long a = c[k], b = c[(k + 1) % c.size()];
      if (wall.count(a) && !wall.count(b)) first.insert(b);
      if (wall.count(b) && !wall.count(a)) first.insert(a);
    }
  };
  for (const auto& q : m.quads) visit(q);
  for (size_t t = 0; t < m.triangles.size(); ++t)
    if (m.triangle_in_ring[t]) visit(m.triangles[t]), ++r.ring_triangles;
  r.first_layer_nodes = first.size();
  r.worst_first_height_error = 0;
  for (long n : first) {
    const Vec2 p = m.nodes.at(n);
    double d = INFINITY;
    for (auto e : m.wall) d = std::min(d, point_segment_distance(p, m.nodes.at(e[0]), m.nodes.at(e[1])));
    r.worst_first_height_error = std::max(r.worst_first_height_error, std::abs(d / h1 - 1));
  }
  for (const auto& q : m.quads)
    r.min_scaled_jacobian = std::min(r.min_scaled_jacobian, quad_quality(m.nodes.at(q[0]), m.nodes.at(q[1]), m.nodes.at(q[2]),
                                                                          m.nodes.at(q[3]), 1).scaled_jacobian);
  for (size_t t = 0; t < m.triangles.size(); ++t) {
    const auto& v = m.triangles[t];
    double& worst = m.triangle_in_ring[t] ? r.min_ring_angle : r.min_unstructured_angle;
    worst = std::min(worst, triangle_quality(m.nodes.at(v[0]), m.nodes.at(v[1]), m.nodes.at(v[2])).min_angle_deg);
  }
  return r;
}

static json airfoil_domain(const json& airfoil, int layers, double h1, double ratio) {
  json doc = json::parse(R"({
    "loops": [
      {"name": "farfield", "kind": "outer", "curves": [{"type": "circle", "center": [0.5, 0], "radius": 10}]},
      {"name": "airfoil", "kind": "hole"}],
    "density": {"type": "min", "terms": [
      {"type": "distance", "h0": 0.003, "growth": 0.15, "hmax": 1.5, "points": [[0, 0], [1, 0]]},
      {"type": "distance", "h0": 0.02, "growth": 0.15, "hmax": 1.5, "loops": ["airfoil"]}]},
    "zones": [{"type": "ring", "inner": "airfoil", "columns": "normal"}]})");
  doc["loops"][1]["airfoil"] = airfoil;
  doc["zones"][0]["layers"] = layers;
  doc["zones"][0]["first_height"] = h1;
  doc["zones"][0]["ratio"] = ratio;
  return doc;
}

static Measured mesh_and_measure(const json& doc, double h1) {
  auto d = std::make_shared<Domain>(parse_domain(doc, "airfoil.json", kSrc + "/tests/data"));
  Pipeline p(d, PipelineOptions{false});
  p.run_to_end();
  INFO(p.state().error);
  REQUIRE_FALSE(p.failed());
  const HybridMesh m = assemble_mesh(p.state());
  REQUIRE(check_mesh(m) == "");
  REQUIRE(mesh_stats(m).conforming);
  return measure(read_msh41(mesh_to_msh41(m)), h1);
}

TEST_CASE("normal columns round blunt trailing edges: first height within 1 %, scaled Jacobian >= 0.5", "[normal-columns]") {
  struct Case {
    const char* name;
    json airfoil;
    int layers;
    double h1, ratio;
  };
  const std::vector<Case> cases = {
      {"NACA0012 blunt", {{"naca", "0012"}, {"points_per_side", 101}, {"closed_te", false}, {"chord", 1}, {"leading_edge", {0, 0}}}, 12, 5e-4, 1.2},
      {"NACA0012 blunt, 20 thin layers", {{"naca", "0012"}, {"points_per_side", 101}, {"closed_te", false}, {"chord", 1}, {"leading_edge", {0, 0}}}, 20, 1e-4, 1.25},
      {"NACA23012 blunt", {{"naca", "23012"}, {"points_per_side", 101}, {"closed_te", false}, {"chord", 1}, {"leading_edge", {0, 0}}}, 10, 1e-3, 1.15},
      {"e211", {{"file", "e211.dat"}, {"chord", 1}, {"leading_edge", {0, 0}}}, 12, 5e-4, 1.2},
      {"Lednicer without counts, blunt", {{"file", "naca0012_blunt_lednicer_nocounts.dat"}, {"chord", 1}, {"leading_edge", {0, 0}}}, 8, 1e-3, 1.1},
  };
  for (const Case& c : cases) {
    INFO(c.name);
    const Measured r = mesh_and_measure(airfoil_domain(c.airfoil, c.layers, c.h1, c.ratio), c.h1);
    CHECK(r.first_layer_nodes > 100);
    CHECK(r.worst_first_height_error < 0.01);
    CHECK(r.min_scaled_jacobian >= 0.5);
    CHECK(r.min_unstructured_angle >= 30.0);
    CHECK(r.min_ring_angle >= 10.0);  // the fans halve layer by layer (3.2-3.3 degrees when dense from the corner)
  }
}

TEST_CASE("normal columns round a sharp trailing edge: a fan of triangles, first height within 1 %", "[normal-columns]") {
  const json naca = {{"naca", "0012"}, {"points_per_side", 101}, {"chord", 1}, {"leading_edge", {0, 0}}};
  const Measured r = mesh_and_measure(airfoil_domain(naca, 12, 5e-4, 1.2), 5e-4);
  CHECK(r.ring_triangles >= 5);  // about 165 degrees: at least 5 sectors
  CHECK(r.worst_first_height_error < 0.01);
  CHECK(r.min_scaled_jacobian >= 0.5);
  CHECK(r.min_unstructured_angle >= 30.0);
}

TEST_CASE("the paper's chord map folding round a blunt trailing edge suggests normal columns", "[normal-columns]") {
  json doc = airfoil_domain({{"naca", "0012"}, {"points_per_side", 101}, {"closed_te", false}, {"chord", 1}, {"leading_edge", {0, 0}}},
                            8, 1e-3, 1.2);
  doc["zones"][0] = {{"inner", "airfoil"}, {"offset", 0.05}, {"layers", 8}};
  auto d = std::make_shared<Domain>(parse_domain(doc, "blunt.json", kSrc));
  Pipeline p(d, PipelineOptions{false});
  p.run_to_end();
  REQUIRE(p.failed());
  CHECK_THAT(p.state().error, Catch::Contains("folds") && Catch::Contains("or columns: normal)"));
}

TEST_CASE("normal columns: bad input is one error naming the key", "[normal-columns]") {
  const json naca = {{"naca", "0012"}, {"points_per_side", 41}, {"closed_te", false}};
  auto error_of = [&](const json& zone) {
    json doc = airfoil_domain(naca, 8, 1e-3, 1.2);
    doc["zones"][0] = zone;
    try {
      parse_domain(doc, "f.json", kSrc);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const json base = {{"inner", "airfoil"}, {"columns", "normal"}, {"layers", 8}, {"first_height", 1e-3}};
  json z = base;
  z["ratio"] = 1.2;
  z["offset"] = 0.0115;  // 1e-3 (1.2^8 - 1)/0.2 = 0.016499
  CHECK_THAT(error_of(z), Catch::StartsWith("f.json: zones[0].offset: ") && Catch::Contains("give two of"));
  z["offset"] = 1e-3 * (std::pow(1.2, 8) - 1) / 0.2;  // agrees: accepted
  CHECK(error_of(z) == "no error");
  z = base;
  z["offset"] = 0.02;  // ratio solved for
  CHECK(error_of(z) == "no error");
  z["offset"] = 0.0005;
  CHECK_THAT(error_of(z), Catch::StartsWith("f.json: zones[0].offset: ") && Catch::Contains("does not fit"));
  z = base;
  z["outer"] = "farfield";
  CHECK_THAT(error_of(z), Catch::StartsWith("f.json: zones[0].outer: a ring with normal columns"));
  z = base;
  z["columns"] = "radial";
  CHECK_THAT(error_of(z), Catch::StartsWith("f.json: zones[0].columns: unknown columns 'radial'"));
  z = base;
  z.erase("first_height");
  CHECK_THAT(error_of(z), Catch::StartsWith("f.json: zones[0]: a geometric ring with normal columns needs 'first_height'"));
  z = {{"inner", "airfoil"}, {"columns", "normal"}, {"layers", 8}, {"distribution", "tanh"}};
  CHECK_THAT(error_of(z), Catch::Contains("needs 'offset'"));
  z["offset"] = 0.02;
  CHECK(error_of(z) == "no error");
  z["first_height"] = 1e-3;
  CHECK_THAT(error_of(z), Catch::StartsWith("f.json: zones[0].first_height: applies to the geometric distribution"));
}
