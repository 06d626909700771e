// Domain files: JSON -> Domain (see README.md "Domain files" for the format). A small set of
// typed accessors keeps the current JSON path so every error says exactly where it is.
#include "io/domain_json.hpp"
#include "io/airfoil.hpp"
#include "sizing/wall_spacing.hpp"
#include "structured/layers.hpp"
#include <fmt/format.h>
#include "io/input_error.hpp"
#include "io/input_file.hpp"
#include "io/names.hpp"
#include <charconv>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>

namespace hymesh {

using nlohmann::json;

namespace {

// The reason of a std::invalid_argument from the geometry code, without the "function_name: "
// prefix it carries for programmers.
std::string reason(const std::invalid_argument& e) {
  std::string what = e.what();
  size_t colon = what.find(": ");
  bool prefixed = colon != std::string::npos && colon > 0;
  for (size_t i = 0; prefixed && i < colon; ++i)
    prefixed = std::isalnum(static_cast<unsigned char>(what[i])) || what[i] == '_';
  return prefixed ? what.substr(colon + 2) : what;
}

class Reader {
 public:
  Reader(std::string file, std::string base_dir) : file_(std::move(file)), base_dir_(std::move(base_dir)) {}

  [[noreturn]] void fail(const std::string& path, const std::string& why) const {
    throw InputError(file_ + ": " + path + ": " + why);
  }

  static const char* type_of(const json& j) {
    switch (j.type()) {
      case json::value_t::null: return "null";
      case json::value_t::boolean: return "a boolean";
      case json::value_t::string: return "a string";
      case json::value_t::array: return "an array";
      case json::value_t::object: return "an object";
      default: return "a number";
    }
  }

  void only_keys(const json& obj, const std::string& path, std::initializer_list<const char*> keys) const {
    if (!obj.is_object()) fail(path, std::string("expected an object, got ") + type_of(obj));
    std::set<std::string> allowed(keys.begin(), keys.end());
    for (auto it = obj.begin(); it != obj.end(); ++it)
      if (!allowed.count(it.key())) {
        std::string list;
        for (const auto& k : allowed) list += (list.empty() ? "" : ", ") + k;
        fail(path + "." + it.key(), "unknown key (expected one of: " + list + ")");
      }
  }

  const json& member(const json& obj, const std::string& path, const char* key) const {
    if (!obj.is_object()) fail(path, std::string("expected an object, got ") + type_of(obj));
    auto it = obj.find(key);
    if (it == obj.end()) fail(path, std::string("missing required key '") + key + "'");
    return *it;
  }

  double number(const json& j, const std::string& path) const {
    if (!j.is_number()) fail(path, std::string("expected a number, got ") + type_of(j));
    double v = j.get<double>();
    if (!std::isfinite(v)) fail(path, "expected a finite number");
    return v;
  }
  double number(const json& obj, const std::string& path, const char* key) const {
    return number(member(obj, path, key), path + "." + key);
  }
  double number_or(const json& obj, const std::string& path, const char* key, double dflt) const {
    return obj.contains(key) ? number(obj, path, key) : dflt;
  }
  // A coordinate or a length: a number of magnitude at most kMaxCoordinate (domain.hpp).
  double in_range(double v, const std::string& path) const {
    if (std::abs(v) > kMaxCoordinate) {
      char buf[128];
      std::snprintf(buf, sizeof buf, "%.3g is out of range: coordinates and lengths must be at most %g in magnitude", v, kMaxCoordinate);
      fail(path, buf);
    }
    return v;
  }
  double length(const json& obj, const std::string& path, const char* key) const {
    return in_range(number(obj, path, key), path + "." + key);
  }
  double length_or(const json& obj, const std::string& path, const char* key, double dflt) const {
    return obj.contains(key) ? length(obj, path, key) : dflt;
  }
  int integer(const json& obj, const std::string& path, const char* key, int lo, int hi) const {
    const json& j = member(obj, path, key);
    std::string p = path + "." + key;
    if (!j.is_number_integer()) fail(p, std::string("expected a whole number, got ") + type_of(j));
    long long v = j.get<long long>();
    if (v < lo || v > hi) fail(p, "must be between " + std::to_string(lo) + " and " + std::to_string(hi) + ", got " + std::to_string(v));
    return int(v);
  }
  int integer_or(const json& obj, const std::string& path, const char* key, int lo, int hi, int dflt) const {
    return obj.contains(key) ? integer(obj, path, key, lo, hi) : dflt;
  }
  std::string string(const json& obj, const std::string& path, const char* key) const {
    const json& j = member(obj, path, key);
    if (!j.is_string()) fail(path + "." + key, std::string("expected a string, got ") + type_of(j));
    return j.get<std::string>();
  }
  std::string string_or(const json& obj, const std::string& path, const char* key, const std::string& dflt) const {
    return obj.contains(key) ? string(obj, path, key) : dflt;
  }
  void check_name(const std::string& name, const std::string& path) const {
    const std::string problem = name_problem(name);
    if (!problem.empty()) fail(path, "the name " + problem + " (names are UTF-8 without control characters or '\"')");
  }
  bool boolean_or(const json& obj, const std::string& path, const char* key, bool dflt) const {
    if (!obj.contains(key)) return dflt;
    const json& j = obj.at(key);
    if (!j.is_boolean()) fail(path + "." + key, std::string("expected true or false, got ") + type_of(j));
    return j.get<bool>();
  }
  Vec2 point(const json& j, const std::string& path) const {
    if (!j.is_array() || j.size() != 2) fail(path, std::string("expected [x, y], got ") + type_of(j));
    return {in_range(number(j[0], path + "[0]"), path + "[0]"), in_range(number(j[1], path + "[1]"), path + "[1]")};
  }
  Vec2 point(const json& obj, const std::string& path, const char* key) const {
    return point(member(obj, path, key), path + "." + key);
  }
  std::vector<Vec2> points(const json& obj, const std::string& path, const char* key, size_t min_count) const {
    const json& j = member(obj, path, key);
    std::string p = path + "." + key;
    if (!j.is_array()) fail(p, std::string("expected an array of [x, y], got ") + type_of(j));
    if (j.size() < min_count)
      fail(p, "needs at least " + std::to_string(min_count) + " points, got " + std::to_string(j.size()));
    std::vector<Vec2> out;
    for (size_t i = 0; i < j.size(); ++i) out.push_back(point(j[i], p + "[" + std::to_string(i) + "]"));
    return out;
  }

  Curve curve(const json& c, const std::string& path) const {
    std::string type = string(c, path, "type");
    if (type == "segment") {
      only_keys(c, path, {"type", "from", "to", "name"});
      return Segment{point(c, path, "from"), point(c, path, "to")};
    }
    if (type == "arc") {
      only_keys(c, path, {"type", "from", "to", "center", "ccw", "name"});
      return Arc{point(c, path, "from"), point(c, path, "to"), point(c, path, "center"),
                 boolean_or(c, path, "ccw", true)};
    }
    if (type == "circle") {
      only_keys(c, path, {"type", "center", "radius", "start_angle", "ccw", "name"});
      Vec2 ctr = point(c, path, "center");
      double r = length(c, path, "radius");
      if (!(r > 0)) fail(path + ".radius", "radius must be positive");
      double a0 = number_or(c, path, "start_angle", 0.0) * M_PI / 180.0;
      Vec2 s = ctr + r * Vec2{std::cos(a0), std::sin(a0)};
      return Arc{s, s, ctr, boolean_or(c, path, "ccw", true)};
    }
    if (type == "bspline" || type == "interpolate") {
      only_keys(c, path, {"type", "control", "points", "degree", "knots", "name"});
      int degree = integer_or(c, path, "degree", 1, 7, 3);
      try {
        if (type == "interpolate") {
          std::vector<Vec2> pts = points(c, path, "points", 2);
          return interpolate_bspline(pts, degree);
        }
        std::vector<Vec2> ctrl = points(c, path, "control", size_t(degree) + 1);
        if (!c.contains("knots")) return make_clamped_bspline(ctrl, degree);
        const json& k = c.at("knots");
        if (!k.is_array()) fail(path + ".knots", "expected an array of numbers");
        std::vector<double> knots;
        for (size_t i = 0; i < k.size(); ++i) knots.push_back(number(k[i], path + ".knots[" + std::to_string(i) + "]"));
        return make_bspline(ctrl, knots, degree);
      } catch (const std::invalid_argument& e) {
        fail(path, reason(e));
      }
    }
    fail(path + ".type", "unknown curve type '" + type + "' (expected segment, arc, circle, bspline or interpolate)");
  }

  // An airfoil loop's profile in its own coordinates and where it was put: what a density source
  // given `relative_to` that loop is placed by.
  struct AirfoilBody {
    AirfoilPlacement placement;
    Vec2 leading_edge{0, 0}, trailing_edge{0, 0};  // own coordinates
  };

  std::vector<Curve> airfoil_curves(const json& a, const std::string& path, bool as_hole, LoopAirfoil& info,
                                    AirfoilBody& body) const {
    only_keys(a, path, {"naca", "file", "points_per_side", "chord", "angle", "leading_edge", "closed_te", "cosine_spacing",
                        "normalise"});
    AirfoilPoints af;
    if (a.contains("naca")) {
      std::string digits = string(a, path, "naca");
      int n = integer_or(a, path, "points_per_side", 3, 100000, 80);
      try {
        const bool closed = boolean_or(a, path, "closed_te", true), cosine = boolean_or(a, path, "cosine_spacing", true);
        af = digits.size() == 5 ? naca5(digits, n, closed, cosine) : naca4(digits, n, closed, cosine);
      } catch (const std::invalid_argument& e) {
        fail(path + ".naca", reason(e));
      }
      info.source = af.name;
      if (a.contains("normalise")) fail(path + ".normalise", "applies to a 'file' only: a NACA formula is unit chord already");
    } else if (a.contains("file")) {
      std::filesystem::path f = string(a, path, "file");
      info.source = f.string();
      info.from_file = true;
      if (f.is_relative()) f = std::filesystem::path(base_dir_) / f;
      af = read_airfoil_file(f.string());
      // Without `normalise` the file's coordinates are kept (a flap stored where it sits behind
      // the main element must stay there); with it the file becomes unit chord, LE at the origin.
      if (boolean_or(a, path, "normalise", false)) {
        try {
          normalise_airfoil(af);
        } catch (const std::invalid_argument& e) {
          fail(path + ".normalise", reason(e));
        }
        info.normalised = true;
      }
    } else {
      fail(path, "an airfoil needs 'naca' (4 or 5 digits) or 'file' (Selig or Lednicer .dat)");
    }
    double chord = length_or(a, path, "chord", 1.0);
    if (!(chord > 0)) fail(path + ".chord", "chord must be positive");
    Vec2 le = a.contains("leading_edge") ? point(a, path, "leading_edge") : Vec2{0, 0};
    body.placement = AirfoilPlacement{chord, number_or(a, path, "angle", 0.0), le};
    body.leading_edge = airfoil_leading_edge(af);
    body.trailing_edge = airfoil_trailing_edge(af);
    place_airfoil(af, body.placement);
    info.chord = chord;
    info.angle_deg = body.placement.angle_deg;
    info.leading_edge = body.placement.to_world(body.leading_edge);
    info.trailing_edge = body.placement.to_world(body.trailing_edge);

    // Selig order (trailing edge, upper surface, leading edge, lower surface) runs counter-
    // clockwise; a hole must run clockwise, so reverse it before building the curves.
    std::vector<Vec2> pts = af.points;
    // With a sharp edge the trailing edge stays first; a blunt loop is reversed whole, so that it
    // still starts and ends at the two ends of the blunt edge.
    if (as_hole) std::reverse(pts.begin() + (af.blunt_trailing_edge ? 0 : 1), pts.end());
    std::vector<Curve> curves;
    // Placing can make points coincide in doubles (a chord of 1 at 1e13 from the origin).
    try {
      if (af.blunt_trailing_edge) {
        // pts[0] and pts.back() are the two ends of the blunt edge: one spline, then a segment.
        curves.push_back(interpolate_bspline(pts, 3));
        curves.push_back(Segment{pts.back(), pts.front()});
      } else {
        pts.push_back(pts.front());  // the sharp trailing edge is the loop's one corner
        curves.push_back(interpolate_bspline(pts, 3));
      }
    } catch (const std::invalid_argument& e) {
      fail(path, "the placed outline: " + reason(e) + " (chord too small for its place?)");
    }
    return curves;
  }

  // A source point: [x, y], or with relative_to "le" / "te" (the body's leading or trailing edge).
  Vec2 source_point(const json& j, const std::string& path, const AirfoilBody* body) const {
    if (j.is_string()) {
      if (!body) fail(path, "'" + j.get<std::string>() + "' names an edge of a body: give 'relative_to' (an airfoil loop)");
      const std::string& which = j.get_ref<const std::string&>();
      if (which == "le") return body->leading_edge;
      if (which == "te") return body->trailing_edge;
      fail(path, "unknown point '" + which + "' (expected [x, y], \"le\" or \"te\")");
    }
    return point(j, path);
  }

  DensityTerm density_term(const json& d, const std::string& path, const std::map<std::string, const Loop*>& loops,
                           const std::map<std::string, AirfoilBody>& bodies) const {
    DensityTerm t;
    t.json_path = path;
    std::string type = d.contains("type") ? string(d, path, "type") : "constant";
    if (type == "constant") {
      only_keys(d, path, {"type", "h"});
      t.kind = DensityTerm::Kind::Constant;
      t.h0 = length(d, path, "h");
      return t;
    }
    if (type == "min")
      fail(path + ".type", "a 'min' term cannot hold another 'min' (expected constant or distance)");
    if (type != "distance")
      fail(path + ".type", "unknown density type '" + type + "' (expected constant, distance or min)");
    only_keys(d, path, {"type", "h0", "growth", "hmin", "hmax", "points", "loops", "lines", "boxes", "wake", "relative_to"});
    t.kind = DensityTerm::Kind::Distance;
    t.h0 = length(d, path, "h0");
    t.growth = number(d, path, "growth");
    t.hmin = length_or(d, path, "hmin", 0.0);
    t.hmax = length_or(d, path, "hmax", 0.0);
    // relative_to: the points, lines, boxes and wake are in an airfoil's own coordinates (those
    // of its formula or file, unit chord when normalised) and go where its chord, angle and
    // leading_edge put it, so a trailing-edge source stays at the trailing edge of a rotated or
    // moved body. h0, hmin, hmax and growth stay world lengths.
    const AirfoilBody* body = nullptr;
    if (d.contains("relative_to")) {
      const std::string name = string(d, path, "relative_to");
      auto it = bodies.find(name);
      if (it == bodies.end())
        fail(path + ".relative_to", loops.count(name) ? "loop '" + name + "' is not an airfoil: sources follow an 'airfoil' loop only"
                                                       : "no loop named '" + name + "'");
      body = &it->second;
    }
    auto to_world = [&](Vec2 own) { return body ? body->placement.to_world(own) : own; };
    if (d.contains("points")) {
      const json& j = d.at("points");
      const std::string p = path + ".points";
      if (!j.is_array()) fail(p, std::string("expected an array of [x, y], got ") + type_of(j));
      if (j.empty()) fail(p, "needs at least 1 points, got 0");
      for (size_t i = 0; i < j.size(); ++i) t.points.push_back(to_world(source_point(j[i], p + "[" + std::to_string(i) + "]", body)));
    }
    if (d.contains("lines")) {
      const json& j = d.at("lines");
      const std::string p = path + ".lines";
      if (!j.is_array() || j.empty()) fail(p, std::string("expected a non-empty array of [[x0, y0], [x1, y1]], got ") + type_of(j));
      for (size_t i = 0; i < j.size(); ++i) {
        const std::string pi = p + "[" + std::to_string(i) + "]";
        if (!j[i].is_array() || j[i].size() != 2) fail(pi, std::string("expected [[x0, y0], [x1, y1]], got ") + type_of(j[i]));
        t.segments.emplace_back(to_world(source_point(j[i][0], pi + "[0]", body)), to_world(source_point(j[i][1], pi + "[1]", body)));
      }
    }
    if (d.contains("boxes")) {
      const json& j = d.at("boxes");
      const std::string p = path + ".boxes";
      if (!j.is_array() || j.empty()) fail(p, std::string("expected a non-empty array of [[xmin, ymin], [xmax, ymax]], got ") + type_of(j));
      for (size_t i = 0; i < j.size(); ++i) {
        const std::string pi = p + "[" + std::to_string(i) + "]";
        if (!j[i].is_array() || j[i].size() != 2) fail(pi, std::string("expected [[xmin, ymin], [xmax, ymax]], got ") + type_of(j[i]));
        const Vec2 lo = point(j[i][0], pi + "[0]"), hi = point(j[i][1], pi + "[1]");
        if (!(lo.x < hi.x && lo.y < hi.y)) fail(pi, "expected [[xmin, ymin], [xmax, ymax]] with xmin < xmax and ymin < ymax");
        // Its centre and axis through the body's map; the map scales lengths by the chord.
        const Vec2 c = to_world(0.5 * (lo + hi)), ex = to_world(Vec2{0.5 * (lo.x + hi.x) + 1, 0.5 * (lo.y + hi.y)}) - c;
        const double scale = norm(ex);
        t.boxes.push_back(SourceBox{c, ex / scale, 0.5 * (hi - lo) * scale});
      }
    }
    if (d.contains("wake")) {
      // A line from the trailing edge downstream: along the world's +x (the free stream, which an
      // angle of attack leaves where it is) or along the chord.
      const std::string p = path + ".wake";
      if (!body) fail(p, "a wake starts at a body's trailing edge: give 'relative_to' (an airfoil loop)");
      const json& w = d.at("wake");
      only_keys(w, p, {"length", "direction"});
      const double len = number(w, p, "length");
      if (!(len > 0)) fail(p + ".length", "must be positive (in chords)");
      const std::string dir = string_or(w, p, "direction", "freestream");
      const Vec2 te = to_world(body->trailing_edge);
      const Vec2 own_chord = body->trailing_edge - body->leading_edge;  // unit length when normalised
      Vec2 end;
      if (dir == "freestream") end = te + Vec2{len * body->placement.chord * norm(own_chord), 0};
      else if (dir == "chord") end = to_world(body->trailing_edge + len * own_chord);
      else fail(p + ".direction", "expected freestream or chord, got '" + dir + "'");
      t.segments.emplace_back(te, end);
    }
    if (d.contains("loops")) {
      const json& ls = d.at("loops");
      if (!ls.is_array()) fail(path + ".loops", "expected an array of loop names");
      for (size_t i = 0; i < ls.size(); ++i) {
        std::string p = path + ".loops[" + std::to_string(i) + "]";
        if (!ls[i].is_string()) fail(p, "expected a loop name");
        auto it = loops.find(ls[i].get<std::string>());
        if (it == loops.end()) fail(p, "no loop named '" + ls[i].get<std::string>() + "'");
        std::vector<Vec2> poly = loop_polygon(*it->second, 64);
        for (size_t k = 0; k < poly.size(); ++k) t.segments.emplace_back(poly[k], poly[(k + 1) % poly.size()]);
      }
    }
    return t;
  }

  // first_height given as {"yplus": Y, "reynolds": RE[, "chord": L]}: the height the flat-plate
  // correlation gives for that y+ (sizing/wall_spacing.hpp); the chord defaults to the inner
  // loop's, when it is an airfoil.
  double first_height_for_yplus(const json& f, const std::string& path, const std::vector<Loop>& loops, int inner) const {
    only_keys(f, path, {"yplus", "reynolds", "chord"});
    const double y_plus = number(f, path, "yplus"), reynolds = number(f, path, "reynolds");
    double chord = 0;
    if (f.contains("chord")) {
      chord = length(f, path, "chord");
    } else {
      const Loop& l = loops[size_t(inner)];
      if (!l.airfoil) fail(path + ".chord", "missing: the inner loop '" + l.name + "' is not an airfoil, so give the chord the Reynolds number is based on");
      chord = dist(l.airfoil->leading_edge, l.airfoil->trailing_edge);
    }
    try {
      return wall_spacing(y_plus, reynolds, chord).first_height;
    } catch (const std::invalid_argument& e) {
      fail(path, reason(e));
    }
  }

  // A ring with columns normal to the wall: its thickness is d_k of the wall-normal heights,
  // h1 (r^k - 1)/(r - 1) for the geometric distribution (offset may replace ratio, which is then
  // solved for; all three must agree), the offset itself for uniform and tanh.
  ZoneSpec normal_columns_zone(const json& z, const std::string& path, const std::vector<Loop>& loops, ZoneSpec s) const {
    if (z.contains("outer"))
      fail(path + ".outer", "a ring with normal columns takes its thickness from first_height, ratio and layers (or offset), not from an outer loop");
    if (z.contains("outer_start") || z.contains("outer_reading"))
      fail(path + (z.contains("outer_start") ? ".outer_start" : ".outer_reading"), "applies to the chord map (columns: chord) only");
    s.layers = integer_or(z, path, "layers", 1, 10000, 2);
    s.distribution = string_or(z, path, "distribution", "geometric");
    if (s.distribution != "uniform" && s.distribution != "geometric" && s.distribution != "tanh")
      fail(path + ".distribution", "unknown distribution '" + s.distribution + "' (expected uniform, geometric or tanh)");
    s.tanh_beta = number_or(z, path, "beta", 2.0);
    if (!(s.tanh_beta > 0)) fail(path + ".beta", "must be positive");
    const bool has_offset = z.contains("offset");
    if (has_offset) {
      s.offset_distance = length(z, path, "offset");
      if (!(s.offset_distance > 0)) fail(path + ".offset", "offset distance must be positive");
    }
    if (s.distribution != "geometric") {
      if (z.contains("first_height") || z.contains("ratio"))
        fail(path + (z.contains("ratio") ? ".ratio" : ".first_height"), "applies to the geometric distribution; a " + s.distribution +
                                                                         " ring with normal columns takes its thickness from offset");
      if (!has_offset) fail(path, "a " + s.distribution + " ring with normal columns needs 'offset' (its thickness)");
      return s;
    }
    if (!z.contains("first_height")) fail(path, "a geometric ring with normal columns needs 'first_height' (the wall-normal height of the first cell)");
    s.first_height = z.at("first_height").is_object()
                         ? first_height_for_yplus(z.at("first_height"), path + ".first_height", loops, s.inner_loop)
                         : length(z, path, "first_height");
    if (!(s.first_height > 0)) fail(path + ".first_height", "must be positive");
    const int k = s.layers;
    const double h1 = s.first_height;
    auto thickness = [&](double r) {
      double t = 0, step = h1;
      for (int j = 0; j < k; ++j) t += step, step *= r;
      return t;
    };
    if (z.contains("ratio")) {
      s.growth_ratio = number(z, path, "ratio");
      if (!(s.growth_ratio > 0)) fail(path + ".ratio", "must be positive");
      const double t = thickness(s.growth_ratio);
      if (has_offset && std::abs(t - s.offset_distance) > 1e-9 * s.offset_distance)
        fail(path + ".offset", fmt::format("first_height {:.6g}, ratio {:.6g} and {} layers give a thickness of {:.9g}, not the offset {:.9g}: give two of first_height, ratio and offset",
                                       h1, s.growth_ratio, k, t, s.offset_distance));
      s.offset_distance = t;
    } else if (has_offset) {
      if (k == 1 ? std::abs(h1 - s.offset_distance) > 1e-9 * s.offset_distance : !(h1 < s.offset_distance))
        fail(path + ".offset", fmt::format("first_height {:.6g} does not fit {} layer{} in the offset {:.6g}", h1, k, k == 1 ? "" : "s", s.offset_distance));
      s.growth_ratio = k == 1 ? 1.0 : geometric_ratio_for_first_layer(h1 / s.offset_distance, k);
      s.offset_distance = thickness(s.growth_ratio);
    } else {
      s.growth_ratio = 1.2;
      s.offset_distance = thickness(s.growth_ratio);
    }
    return s;
  }

  ZoneSpec zone(const json& z, const std::string& path, const std::map<std::string, int>& loop_index,
                const std::vector<Loop>& loops) const {
    only_keys(z, path, {"type", "inner", "outer", "offset", "layers", "distribution", "first_height", "ratio",
                        "beta", "outer_reading", "outer_start", "columns"});
    ZoneSpec s;
    s.json_path = path;
    std::string type = string_or(z, path, "type", "ring");
    if (type != "ring") fail(path + ".type", "unknown zone type '" + type + "' (expected ring)");
    auto loop_ref = [&](const char* key) {
      std::string name = string(z, path, key);
      auto it = loop_index.find(name);
      if (it == loop_index.end()) fail(path + "." + key, "no loop named '" + name + "'");
      return it->second;
    };
    s.inner_loop = loop_ref("inner");
    s.columns = string_or(z, path, "columns", "chord");
    if (s.columns != "chord" && s.columns != "normal")
      fail(path + ".columns", "unknown columns '" + s.columns + "' (expected chord or normal)");
    if (s.columns == "normal") return normal_columns_zone(z, path, loops, std::move(s));
    if (z.contains("outer") && z.contains("offset")) fail(path, "give either 'outer' or 'offset', not both");
    if (z.contains("outer")) {
      s.outer_loop = loop_ref("outer");
    } else if (z.contains("offset")) {
      s.offset_distance = length(z, path, "offset");
      if (!(s.offset_distance > 0)) fail(path + ".offset", "offset distance must be positive");
    } else {
      fail(path, "a ring needs 'outer' (a loop name) or 'offset' (a distance)");
    }
    s.layers = integer_or(z, path, "layers", 1, 10000, 2);
    s.distribution = string_or(z, path, "distribution", "uniform");
    if (s.distribution != "uniform" && s.distribution != "geometric" && s.distribution != "tanh")
      fail(path + ".distribution", "unknown distribution '" + s.distribution + "' (expected uniform, geometric or tanh)");
    if (z.contains("first_height") && z.at("first_height").is_object()) {
      s.first_height = first_height_for_yplus(z.at("first_height"), path + ".first_height", loops, s.inner_loop);
    } else {
      s.first_height = length_or(z, path, "first_height", 0.0);
    }
    s.growth_ratio = number_or(z, path, "ratio", 1.2);
    s.tanh_beta = number_or(z, path, "beta", 2.0);
    if (s.first_height < 0) fail(path + ".first_height", "must not be negative");
    if (!(s.growth_ratio > 0)) fail(path + ".ratio", "must be positive");
    if (!(s.tanh_beta > 0)) fail(path + ".beta", "must be positive");
    // A ring's thickness is fixed by its outer loop or offset, and with k layers a geometric
    // distribution has one free parameter: first_height and ratio together over-determine it
    // (ratio used to be ignored silently then).
    if (s.first_height > 0 && z.contains("ratio"))  // first_height 0 means "use the ratio"
      fail(path + ".ratio", "give first_height or ratio, not both: with the ring's thickness and " + std::to_string(s.layers) +
                                " layers, one decides the other");
    s.outer_reading = string_or(z, path, "outer_reading", "interpolate");
    if (s.outer_reading != "interpolate" && s.outer_reading != "control-points")
      fail(path + ".outer_reading", "expected interpolate or control-points");
    s.outer_start = integer_or(z, path, "outer_start", -1, 1 << 30, -1);
    // An offset ring's outer row is made from the inner loop's own points, one for one, so its
    // u = 0 column is fixed; an outer_start there would be silently ignored.
    if (z.contains("offset") && z.contains("outer_start"))
      fail(path + ".outer_start", "applies to a ring with an 'outer' loop only; an offset ring's columns start at the inner loop's first point");
    return s;
  }

  Domain domain(const json& doc) const {
    Domain d;
    d.source_file = file_;
    if (!doc.is_object()) fail("(top)", std::string("expected an object, got ") + type_of(doc));
    only_keys(doc, "(top)", {"name", "description", "loops", "density", "zones"});
    d.name = string_or(doc, "(top)", "name", std::filesystem::path(file_).stem().string());
    if (doc.contains("name")) check_name(d.name, "name");
    const json& loops = member(doc, "(top)", "loops");
    if (!loops.is_array() || loops.empty()) fail("loops", "expected a non-empty array of loops");
    std::map<std::string, int> loop_index;
    std::map<std::string, AirfoilBody> bodies;
    for (size_t i = 0; i < loops.size(); ++i) {
      std::string path = "loops[" + std::to_string(i) + "]";
      const json& l = loops[i];
      only_keys(l, path, {"name", "kind", "curves", "airfoil", "boundary"});
      Loop loop;
      loop.json_path = path;
      loop.name = string_or(l, path, "name", "loop" + std::to_string(i));
      check_name(loop.name, path + ".name");
      if (l.contains("boundary")) {
        loop.boundary = string(l, path, "boundary");
        check_name(loop.boundary, path + ".boundary");
        if (loop.boundary.empty()) fail(path + ".boundary", "must not be empty");
      }
      std::string kind = string(l, path, "kind");
      if (kind == "outer") loop.kind = LoopKind::Outer;
      else if (kind == "hole") loop.kind = LoopKind::Hole;
      else if (kind == "interior") loop.kind = LoopKind::Interior;
      else fail(path + ".kind", "unknown loop kind '" + kind + "' (expected outer, hole or interior)");
      if (loop_index.count(loop.name)) fail(path + ".name", "two loops are named '" + loop.name + "'");
      if (l.contains("curves") == l.contains("airfoil")) fail(path, "a loop needs either 'curves' or 'airfoil'");
      if (l.contains("airfoil")) {
        LoopAirfoil info;
        loop.curves = airfoil_curves(l.at("airfoil"), path + ".airfoil", loop.kind != LoopKind::Outer, info, bodies[loop.name]);
        loop.airfoil = info;
        for (size_t c = 0; c < loop.curves.size(); ++c)
          loop.curve_paths.push_back(path + ".airfoil" + (c ? "(trailing edge)" : ""));
      } else {
        const json& cs = l.at("curves");
        if (!cs.is_array() || cs.empty()) fail(path + ".curves", "expected a non-empty array of curves");
        for (size_t c = 0; c < cs.size(); ++c) {
          std::string cp = path + ".curves[" + std::to_string(c) + "]";
          loop.curves.push_back(curve(cs[c], cp));
          loop.curve_paths.push_back(cp);
          std::string curve_name;
          if (cs[c].contains("name")) {
            curve_name = string(cs[c], cp, "name");
            check_name(curve_name, cp + ".name");
            if (curve_name.empty()) fail(cp + ".name", "must not be empty");
          }
          loop.curve_names.push_back(curve_name);
        }
      }
      loop_index[loop.name] = int(i);
      d.loops.push_back(std::move(loop));
    }
    validate_and_orient(d);

    std::map<std::string, const Loop*> by_name;
    for (const Loop& l : d.loops) by_name[l.name] = &l;
    const json& dens = member(doc, "(top)", "density");
    if (dens.is_object() && dens.value("type", "") == "min") {
      only_keys(dens, "density", {"type", "terms"});
      const json& terms = member(dens, "density", "terms");
      if (!terms.is_array() || terms.empty()) fail("density.terms", "expected a non-empty array of density terms");
      for (size_t i = 0; i < terms.size(); ++i)
        d.density.terms.push_back(density_term(terms[i], "density.terms[" + std::to_string(i) + "]", by_name, bodies));
    } else {
      if (!dens.is_object()) fail("density", std::string("expected an object, got ") + type_of(dens));
      d.density.terms.push_back(density_term(dens, "density", by_name, bodies));
    }
    d.density.validate(file_);

    if (doc.contains("zones")) {
      const json& zs = doc.at("zones");
      if (!zs.is_array()) fail("zones", "expected an array of zones");
      for (size_t i = 0; i < zs.size(); ++i) d.zones.push_back(zone(zs[i], "zones[" + std::to_string(i) + "]", loop_index, d.loops));
      validate_zones(d);
    }
    return d;
  }

 private:
  std::string file_, base_dir_;
};

}  // namespace

namespace {

// The byte (1-based) where an array or object opens more than kMaxJsonDepth levels deep, or 0.
// nlohmann's parser is iterative, but copying, comparing and destroying a document recurse, so a
// deep document would overflow the stack later; it is refused before it is parsed. Brackets inside
// strings do not count.
std::size_t too_deep_at(const std::string& text) {
  std::size_t depth = 0;
  bool in_string = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (c == '\\') ++i;
      else if (c == '"') in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxJsonDepth) return i + 1;
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
  }
  return 0;
}

void check_json_depth(const std::string& text, const std::string& source) {
  if (std::size_t at = too_deep_at(text))
    throw InputError(source + ": nesting deeper than " + std::to_string(kMaxJsonDepth) + " levels at byte " +
                     std::to_string(at));
}

}  // namespace

json read_json_file(const std::string& path) {
  const std::string text = read_input_file(path, "JSON file");
  check_json_depth(text, path);
  try {
    return json::parse(text);
  } catch (const json::parse_error& e) {
    // Turn the byte offset into line:column for the message.
    size_t line = 1, col = 1;
    for (size_t i = 0; i + 1 < e.byte && i < text.size(); ++i) {
      if (text[i] == '\n') ++line, col = 1;
      else ++col;
    }
    std::string what = e.what();
    auto pos = what.find("syntax error");
    throw InputError(path + ":" + std::to_string(line) + ":" + std::to_string(col) + ": invalid JSON: " +
                     (pos == std::string::npos ? what : what.substr(pos)));
  } catch (const json::exception& e) {  // e.g. a number too large for a double
    std::string what = e.what();
    auto pos = what.find("] ");
    throw InputError(path + ": invalid JSON: " + (pos == std::string::npos ? what : what.substr(pos + 2)));
  }
}

Domain parse_domain(const json& doc, const std::string& file_name, const std::string& base_dir) {
  try {
    return Reader(file_name, base_dir).domain(doc);
  } catch (const json::exception& e) {
    // A safety net: every shape the reader expects is checked first, so this means a check is
    // missing; the user still gets one line instead of a crash.
    throw InputError(file_name + ": unexpected document structure (" + std::string(e.what()) + ")");
  }
}

Domain read_domain_file(const std::string& path) {
  json doc = read_json_file(path);
  std::string base = std::filesystem::path(path).parent_path().string();
  return parse_domain(doc, path, base.empty() ? "." : base);
}

void apply_override(json& doc, const std::string& assignment, const std::string& file_name) {
  auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError("--set " + assignment + ": expected PATH=VALUE, e.g. zones[0].layers=12");
  std::string path = assignment.substr(0, eq), value = assignment.substr(eq + 1);
  json* node = &doc;
  size_t i = 0;
  while (i < path.size()) {
    if (path[i] == '.') { ++i; continue; }
    if (path[i] == '[') {
      size_t close = path.find(']', i);
      if (close == std::string::npos) throw InputError("--set " + assignment + ": unclosed '['");
      std::string idx = path.substr(i + 1, close - i - 1);
      size_t k = 0;
      const auto [end, ec] = std::from_chars(idx.data(), idx.data() + idx.size(), k);
      if (idx.empty() || ec != std::errc() || end != idx.data() + idx.size())
        throw InputError("--set " + assignment + ": bad index '" + idx + "' (expected a decimal number)");
      if (!node->is_array() || k >= node->size())
        throw InputError(file_name + ": " + path.substr(0, close + 1) + ": no such element (from --set)");
      node = &(*node)[k];
      i = close + 1;
      continue;
    }
    size_t end = path.find_first_of(".[", i);
    std::string key = path.substr(i, end == std::string::npos ? std::string::npos : end - i);
    bool last = end == std::string::npos;
    // The last key may be new (a default the file leaves out, e.g. zones[0].layers).
    if (!node->is_object() || (!node->contains(key) && !last))
      throw InputError(file_name + ": " + path.substr(0, end) + ": no such key (from --set)");
    node = &(*node)[key];
    i = end == std::string::npos ? path.size() : end;
  }
  if (node->is_object() || node->is_array())
    throw InputError(file_name + ": " + path + ": --set replaces scalars only; this is an " +
                     (node->is_object() ? "object" : "array"));
  check_json_depth(value, "--set " + path);
  json parsed = json::parse(value, nullptr, false);
  if (parsed.is_discarded()) {
    // Not JSON: taken as a string, unless it reads as a number a double cannot hold (1e999).
    double d = 0;
    const auto [end, ec] = std::from_chars(value.data(), value.data() + value.size(), d);
    if (ec == std::errc::result_out_of_range && end == value.data() + value.size())
      throw InputError(file_name + ": " + path + ": " + value + " is out of the range of a double (from --set)");
    parsed = json(value);
  } else if (node->is_string() && (parsed.is_number() || parsed.is_boolean())) {
    // The file holds a string here, so the text is meant as one: naca=2412 is the section "2412"
    // (a NACA designation, a name), not the number 2412 the schema would then refuse.
    parsed = json(value);
  }
  *node = std::move(parsed);
}

}  // namespace hymesh
