// Airfoil loops: the NACA 4-digit section formulas and a reader for Selig and Lednicer coordinate
// files, both giving one counter-clockwise point loop in Selig order (see airfoil.hpp). The reader
// validates what the later stages rely on (paper §2: boundary loops are simple closed curves):
// finite numbers, enough distinct points, no repeated consecutive points, and a loop that does not
// cross or touch itself (decided with exact predicates by geometry/polygon.hpp).
#include "io/airfoil.hpp"

#include "geometry/polygon.hpp"
#include "io/input_error.hpp"
#include "io/input_file.hpp"

#include <algorithm>
#include <functional>
#include <charconv>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace hymesh {

namespace {

struct TextLine {
  int number = 0;  // 1-based line number in the source
  std::vector<std::string_view> tokens;
  std::string_view text;  // the whole line without the line break
};

struct NumberedPoint {
  Vec2 p;
  int line = 0;
};

[[noreturn]] void fail(const std::string& source, int line, const std::string& reason) {
  throw InputError(source + ":" + std::to_string(line) + ": " + reason);
}

std::string format_point(Vec2 p) {
  std::ostringstream out;
  out << "(" << p.x << ", " << p.y << ")";
  return out.str();
}

bool is_separator(char c) { return c == ' ' || c == '\t' || c == '\r' || c == ',' || c == '\f' || c == '\v'; }

// Non-blank lines of the text, split into tokens; blank lines only advance the line count.
std::vector<TextLine> split_lines(std::string_view text, int& total_lines) {
  std::vector<TextLine> lines;
  total_lines = 0;
  std::size_t pos = 0;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(pos, end - pos);
    ++total_lines;
    TextLine parsed;
    parsed.number = total_lines;
    std::size_t i = 0;
    while (i < line.size()) {
      while (i < line.size() && is_separator(line[i])) ++i;
      std::size_t start = i;
      while (i < line.size() && !is_separator(line[i])) ++i;
      if (i > start) parsed.tokens.push_back(line.substr(start, i - start));
    }
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ' || line.back() == '\t'))
      line.remove_suffix(1);
    parsed.text = line;
    if (!parsed.tokens.empty()) lines.push_back(parsed);
    pos = end + 1;
  }
  return lines;
}

// The whole token must be a number; from_chars also accepts "nan" and "inf", which the caller
// rejects with its own message.
bool parse_number(std::string_view token, double& value) {
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  if (token.empty()) return false;
  const char* first = token.data();
  const char* last = token.data() + token.size();
  auto [end, error] = std::from_chars(first, last, value);
  return error == std::errc() && end == last;
}

// A name line is one whose first token is not a number. Words such as "NaN" or "Infinity" that
// from_chars would accept still start a name ("NAN-1 AIRFOIL"), so a number must also start
// with a digit, a sign or a point.
bool starts_with_number(std::string_view token) {
  double value = 0.0;
  const char c = token.empty() ? '\0' : token.front();
  const bool numeric_start = (c >= '0' && c <= '9') || c == '+' || c == '-' || c == '.';
  return numeric_start && parse_number(token, value);
}

// Messages quote a token only when the file is plausibly an airfoil file (an earlier line held a
// point) and the token looks like a mistyped number (at most 16 letters, digits, '.', '+', '-'):
// a wrong path, e.g. a system file, never has its contents echoed.
std::string excerpt(std::string_view token, bool plausible, const char* otherwise) {
  bool number_like = plausible && token.size() <= 16;
  for (char c : token)
    number_like = number_like && ((c >= '0' && c <= '9') || (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') ||
                                  c == '.' || c == '+' || c == '-');
  if (!number_like) return otherwise;
  std::string quoted(1, '\'');
  quoted.append(token);
  quoted += '\'';
  return quoted;
}

// after_points: a line before this one held a point.
Vec2 parse_point_line(const TextLine& line, const std::string& source, bool after_points) {
  double values[2] = {0.0, 0.0};
  for (std::size_t k = 0; k < line.tokens.size(); ++k) {
    double value = 0.0;
    if (!parse_number(line.tokens[k], value))
      fail(source, line.number,
           "non-numeric text " + excerpt(line.tokens[k], after_points, "in the coordinates") +
               " (expected two numbers: x y)");
    if (k < 2) values[k] = value;
  }
  if (line.tokens.size() == 1)
    fail(source, line.number, "expected two numbers (x y), found only one");
  if (line.tokens.size() > 2)
    fail(source, line.number,
         "expected two numbers (x y), found " + std::to_string(line.tokens.size()));
  for (std::size_t k = 0; k < 2; ++k)
    if (!std::isfinite(values[k]))
      fail(source, line.number,
           "coordinate " + excerpt(line.tokens[k], after_points, std::to_string(k + 1).c_str()) +
               " is not a finite number (NaN or inf)");
  return {values[0], values[1]};
}

std::string file_stem(const std::string& path) {
  std::size_t slash = path.find_last_of("/\\");
  std::string base = slash == std::string::npos ? path : path.substr(slash + 1);
  std::size_t dot = base.find_last_of('.');
  if (dot != std::string::npos && dot > 0) base.resize(dot);
  return base;
}

// Edges are i -> i+1 (mod n). Two edges that share a vertex may only meet there, i.e. must not
// fold back along each other; all other pairs must be disjoint (the exact test of
// geometry/polygon.hpp, the one every boundary loop goes through).
void check_simple_loop(const std::vector<Vec2>& points, const std::vector<NumberedPoint>& loop,
                       const std::string& source) {
  const std::size_t n = loop.size();
  const auto contact = find_self_intersection(points);
  if (!contact) return;
  const std::size_t first_edge = std::size_t(contact->segment_a), second_edge = std::size_t(contact->segment_b);
  if (second_edge == first_edge + 1 || (first_edge == 0 && second_edge == n - 1)) {
    const std::size_t shared = second_edge == first_edge + 1 ? second_edge : 0;
    fail(source, loop[shared].line, "the outline folds back on itself at " + format_point(loop[shared].p));
  }
  auto edge_lines = [&](std::size_t e) {
    return "lines " + std::to_string(loop[e].line) + "-" + std::to_string(loop[(e + 1) % n].line);
  };
  fail(source, loop[second_edge].line,
       "the outline crosses itself (upper and lower surfaces crossed?): the edge on " +
           edge_lines(second_edge) + " meets the edge on " + edge_lines(first_edge));
}

// Turns the points in Selig order (first and last possibly repeating the trailing edge) into the
// validated, counter-clockwise loop.
AirfoilPoints finish_loop(std::vector<NumberedPoint> raw, std::string name,
                          const std::string& source, int last_line) {
  if (raw.empty()) fail(source, std::max(last_line, 1), "no coordinates in the file");

  BBox box;
  for (const NumberedPoint& q : raw) box.add(q.p);
  const double tolerance = 1e-9 * box.diagonal();
  auto coincide = [&](Vec2 a, Vec2 b) { return dist(a, b) <= tolerance; };

  for (std::size_t i = 1; i < raw.size(); ++i)
    if (coincide(raw[i].p, raw[i - 1].p))
      fail(source, raw[i].line,
           "point " + format_point(raw[i].p) + " repeats the previous point (line " +
               std::to_string(raw[i - 1].line) + ")");

  bool blunt = true;
  if (raw.size() >= 2 && coincide(raw.front().p, raw.back().p)) {
    raw.pop_back();
    blunt = false;
  }
  if (raw.size() < 5)
    fail(source, raw.back().line,
         "only " + std::to_string(raw.size()) + (raw.size() == 1 ? " point" : " points") +
             ", an airfoil needs at least 5");

  std::vector<Vec2> points;
  points.reserve(raw.size());
  for (const NumberedPoint& q : raw) points.push_back(q.p);
  check_simple_loop(points, raw, source);

  const double area = polygon_signed_area(points);
  if (std::abs(area) <= 1e-12 * box.diagonal() * box.diagonal())
    fail(source, raw.back().line, "the outline encloses no area");
  if (area < 0.0) {
    // The file ran TE -> lower -> LE -> upper. Reverse, keeping the trailing edge first: with a
    // blunt edge the other trailing edge point becomes the first one.
    if (blunt) std::reverse(raw.begin(), raw.end());
    else std::reverse(raw.begin() + 1, raw.end());
  }

  AirfoilPoints result;
  result.name = std::move(name);
  result.blunt_trailing_edge = blunt;
  result.points.reserve(raw.size());
  for (const NumberedPoint& q : raw) result.points.push_back(q.p);
  return result;
}

bool is_whole_count(double v) { return v >= 2.0 && v <= 1e7 && std::floor(v) == v; }

// A Lednicer file without its counts line (many UIUC files and most hand-made ones): the upper
// surface LE -> TE, then the lower surface LE -> TE, usually after a blank line. Read as one
// Selig run it "crosses itself", so it is recognised by its shape: the first point is the
// leading edge (the least x, within 1 % of the chord) and exactly once the run jumps from the
// trailing edge straight back to the leading edge (both ends within 5 % of the chord, so a lower
// surface whose own leading edge point is left out still counts). A Selig run starts
// at the trailing edge and never jumps, so it is never taken for one. Returns the index of the
// first lower-surface point, or 0 when the run is not of this layout.
std::size_t lednicer_restart(const std::vector<NumberedPoint>& run) {
  if (run.size() < 5) return 0;
  double x_min = run[0].p.x, x_max = run[0].p.x;
  for (const NumberedPoint& q : run) x_min = std::min(x_min, q.p.x), x_max = std::max(x_max, q.p.x);
  const double chord = x_max - x_min;
  if (!(chord > 0.0) || run[0].p.x - x_min > 0.01 * chord) return 0;
  std::size_t restart = 0;
  for (std::size_t k = 1; k < run.size(); ++k) {
    const bool from_trailing_edge = run[k - 1].p.x >= x_max - 0.05 * chord;
    const bool to_leading_edge = run[k].p.x <= x_min + 0.05 * chord;
    if (from_trailing_edge && to_leading_edge) {
      if (restart != 0) return 0;  // two jumps: not two surfaces
      restart = k;
    }
  }
  return restart >= 2 && run.size() - restart >= 2 ? restart : 0;
}

// Upper LE -> TE then lower LE -> TE, in Selig order: the upper surface reversed, then the lower
// one without its leading edge point when it repeats the upper one's.
std::vector<NumberedPoint> surfaces_to_selig(const std::vector<NumberedPoint>& surfaces,
                                             std::size_t lower_start) {
  std::vector<NumberedPoint> points;
  points.reserve(surfaces.size());
  for (std::size_t k = lower_start; k-- > 0;) points.push_back(surfaces[k]);
  BBox box;
  for (const NumberedPoint& q : surfaces) box.add(q.p);
  std::size_t first_lower = lower_start;
  if (dist(surfaces[lower_start].p, surfaces[0].p) <= 1e-9 * box.diagonal()) ++first_lower;
  for (std::size_t k = first_lower; k < surfaces.size(); ++k) points.push_back(surfaces[k]);
  return points;
}

// The profile of a NACA section from its thickness and mean line (x in [0, 1] -> y_c, slope):
// the thickness laid off perpendicular to the mean line at n chord stations on each surface.
AirfoilPoints naca_profile(std::string name, double thickness, double a4,
                           const std::function<double(double, double&)>& mean_line, int points_per_side, bool closed_te,
                           bool cosine_spacing) {
  auto half_thickness = [&](double x) {
    return 5.0 * thickness *
           (0.2969 * std::sqrt(x) + x * (-0.1260 + x * (-0.3516 + x * (0.2843 + x * a4))));
  };
  const int n = points_per_side;
  std::vector<Vec2> upper(n), lower(n);
  for (int i = 0; i < n; ++i) {
    const double s = static_cast<double>(i) / (n - 1);
    double x = cosine_spacing ? 0.5 * (1.0 - std::cos(std::numbers::pi * s)) : s;
    if (i == n - 1) x = 1.0;
    double slope = 0.0;
    const double yc = mean_line(x, slope);
    const double yt = (closed_te && i == n - 1) ? 0.0 : half_thickness(x);
    const double theta = std::atan(slope);
    upper[i] = {x - yt * std::sin(theta), yc + yt * std::cos(theta)};
    lower[i] = {x + yt * std::sin(theta), yc - yt * std::cos(theta)};
  }

  AirfoilPoints result;
  result.name = std::move(name);
  result.blunt_trailing_edge = !closed_te;
  for (int i = n - 1; i >= 0; --i) result.points.push_back(upper[i]);
  const int lower_end = closed_te ? n - 1 : n;  // closed: the lower TE is the first point
  for (int i = 1; i < lower_end; ++i) result.points.push_back(lower[i]);
  return result;
}

}  // namespace

AirfoilPoints naca4(const std::string& digits, int points_per_side, bool closed_te,
                    bool cosine_spacing) {
  if (digits.size() != 4 || !std::all_of(digits.begin(), digits.end(),
                                         [](char c) { return c >= '0' && c <= '9'; }))
    throw std::invalid_argument("naca4: '" + digits + "' is not a 4-digit NACA designation");
  if (points_per_side < 3)
    throw std::invalid_argument("naca4: points_per_side must be at least 3, got " +
                                std::to_string(points_per_side));
  const double max_camber = (digits[0] - '0') / 100.0;
  const double camber_pos = (digits[1] - '0') / 10.0;
  const double thickness = std::stoi(digits.substr(2)) / 100.0;
  if (thickness <= 0.0) throw std::invalid_argument("naca4: '" + digits + "' has zero thickness");
  if (max_camber > 0.0 && camber_pos <= 0.0)
    throw std::invalid_argument("naca4: '" + digits + "' has camber but no camber position");
  const double a4 = closed_te ? -0.1036 : -0.1015;

  // Mean line y_c and its slope: one parabola ahead of the maximum camber, another behind it.
  auto mean_line = [&](double x, double& slope) {
    if (max_camber == 0.0) { slope = 0.0; return 0.0; }
    const double p = camber_pos, m = max_camber;
    if (x < p) {
      slope = 2.0 * m / (p * p) * (p - x);
      return m / (p * p) * (2.0 * p * x - x * x);
    }
    slope = 2.0 * m / ((1.0 - p) * (1.0 - p)) * (p - x);
    return m / ((1.0 - p) * (1.0 - p)) * ((1.0 - 2.0 * p) + 2.0 * p * x - x * x);
  };

  return naca_profile("NACA " + digits, thickness, a4, mean_line, points_per_side, closed_te, cosine_spacing);
}

AirfoilPoints naca5(const std::string& digits, int points_per_side, bool closed_te, bool cosine_spacing) {
  if (digits.size() != 5 || !std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; }))
    throw std::invalid_argument("naca5: '" + digits + "' is not a 5-digit NACA designation");
  if (points_per_side < 3)
    throw std::invalid_argument("naca5: points_per_side must be at least 3, got " + std::to_string(points_per_side));
  const int design_lift = digits[0] - '0', position = digits[1] - '0', reflex = digits[2] - '0';
  const double thickness = std::stoi(digits.substr(3)) / 100.0;
  if (thickness <= 0.0) throw std::invalid_argument("naca5: '" + digits + "' has zero thickness");
  if (design_lift == 0) throw std::invalid_argument("naca5: '" + digits + "' has no design lift (first digit 0)");
  if (reflex > 1) throw std::invalid_argument("naca5: '" + digits + "': the third digit is 0 (normal) or 1 (reflexed)");
  // Abbott & von Doenhoff's table of the mean lines for a design lift coefficient of 0.3 (first
  // digit 2), scaled linearly for the others: m (where the cubic ends) and k1, and for reflexed
  // lines k2/k1. Normal lines for P = 1..5; reflexed lines for P = 2..5.
  struct Line { double m, k1, k2_over_k1; };
  static const Line normal[5] = {{0.0580, 361.4, 0}, {0.1260, 51.64, 0}, {0.2025, 15.957, 0}, {0.2900, 6.643, 0},
                                 {0.3910, 3.230, 0}};
  static const Line reflexed[5] = {{0, 0, 0}, {0.1300, 51.99, 0.000764}, {0.2170, 15.793, 0.00677},
                                   {0.3180, 6.520, 0.0303}, {0.4410, 3.191, 0.1355}};
  if (position < 1 || position > 5 || (reflex && position < 2))
    throw std::invalid_argument("naca5: '" + digits + "': no tabulated mean line " + digits.substr(0, 3) +
                                " (normal lines 210-250, reflexed 221-251)");
  const Line line = (reflex ? reflexed : normal)[position - 1];
  const double scale = design_lift / 2.0, m = line.m, k1 = line.k1, r = line.k2_over_k1;
  auto mean_line = [&](double x, double& slope) {
    if (!reflex) {
      if (x < m) {
        slope = scale * k1 / 6.0 * (3 * x * x - 6 * m * x + m * m * (3 - m));
        return scale * k1 / 6.0 * (x * x * x - 3 * m * x * x + m * m * (3 - m) * x);
      }
      slope = -scale * k1 * m * m * m / 6.0;
      return scale * k1 * m * m * m / 6.0 * (1 - x);
    }
    const double tail = r * (1 - m) * (1 - m) * (1 - m) + m * m * m;
    if (x < m) {
      slope = scale * k1 / 6.0 * (3 * (x - m) * (x - m) - tail);
      return scale * k1 / 6.0 * ((x - m) * (x - m) * (x - m) - tail * x + m * m * m);
    }
    slope = scale * k1 / 6.0 * (3 * r * (x - m) * (x - m) - tail);
    return scale * k1 / 6.0 * (r * (x - m) * (x - m) * (x - m) - tail * x + m * m * m);
  };
  const double a4 = closed_te ? -0.1036 : -0.1015;
  return naca_profile("NACA " + digits, thickness, a4, mean_line, points_per_side, closed_te, cosine_spacing);
}

Vec2 AirfoilPlacement::to_world(Vec2 own) const {
  const double angle = angle_deg * std::numbers::pi / 180.0;
  const double c = std::cos(angle), s = std::sin(angle);
  const Vec2 q = chord * own;
  // Clockwise rotation by the angle of attack: nose up, trailing edge down.
  return leading_edge + Vec2{c * q.x + s * q.y, -s * q.x + c * q.y};
}

void place_airfoil(AirfoilPoints& airfoil, const AirfoilPlacement& placement) {
  if (!(placement.chord > 0.0) || !std::isfinite(placement.chord))
    throw std::invalid_argument("place_airfoil: chord must be positive and finite");
  for (Vec2& p : airfoil.points) p = placement.to_world(p);
}

void place_airfoil(AirfoilPoints& airfoil, double chord, double angle_deg, Vec2 leading_edge_pos) {
  place_airfoil(airfoil, AirfoilPlacement{chord, angle_deg, leading_edge_pos});
}

Vec2 airfoil_trailing_edge(const AirfoilPoints& airfoil) {
  if (airfoil.points.empty()) return {0, 0};
  if (!airfoil.blunt_trailing_edge) return airfoil.points.front();
  return 0.5 * (airfoil.points.front() + airfoil.points.back());
}

Vec2 airfoil_leading_edge(const AirfoilPoints& airfoil) {
  const Vec2 te = airfoil_trailing_edge(airfoil);
  Vec2 best = te;
  double best_d2 = -1;
  for (const Vec2& p : airfoil.points) {
    const double d2 = dot2(p - te, p - te);
    if (d2 > best_d2) best_d2 = d2, best = p;  // the first of equals: deterministic
  }
  return best;
}

void normalise_airfoil(AirfoilPoints& airfoil) {
  const Vec2 le = airfoil_leading_edge(airfoil), te = airfoil_trailing_edge(airfoil);
  const Vec2 chord = te - le;
  const double length = std::hypot(chord.x, chord.y);
  if (!(length > 0.0)) throw std::invalid_argument("the leading and trailing edges coincide");
  const double c = chord.x / length, s = chord.y / length;
  for (Vec2& p : airfoil.points) {
    const Vec2 q = p - le;
    // Rotate the chord onto +x (by minus its direction), then scale to unit chord.
    p = Vec2{(c * q.x + s * q.y) / length, (-s * q.x + c * q.y) / length};
  }
}

AirfoilPoints parse_airfoil(std::string_view text, const std::string& source_name) {
  if (text.starts_with("\xef\xbb\xbf")) text.remove_prefix(3);  // a UTF-8 byte order mark
  int total_lines = 0;
  const std::vector<TextLine> lines = split_lines(text, total_lines);
  if (lines.empty()) fail(source_name, 1, "empty file (no name line and no coordinates)");

  std::size_t next = 0;
  std::string name = file_stem(source_name);
  if (!starts_with_number(lines[0].tokens[0])) {
    std::string_view trimmed = lines[0].text;
    while (!trimmed.empty() && (trimmed.front() == ' ' || trimmed.front() == '\t'))
      trimmed.remove_prefix(1);
    name = std::string(trimmed);
    next = 1;
  }
  if (next == lines.size())
    fail(source_name, lines.back().number, "no coordinates after the name line");

  std::vector<NumberedPoint> points;
  const Vec2 first = parse_point_line(lines[next], source_name, false);
  if (first.x > 1.0 && first.y > 1.0) {
    // Lednicer: counts line, then upper LE -> TE, then lower LE -> TE.
    const int counts_line = lines[next].number;
    if (!is_whole_count(first.x) || !is_whole_count(first.y))
      fail(source_name, counts_line,
           "Lednicer counts line must hold two whole numbers of points (at least 2 each)");
    const std::size_t upper_count = static_cast<std::size_t>(first.x);
    const std::size_t lower_count = static_cast<std::size_t>(first.y);
    std::vector<NumberedPoint> surface;
    for (std::size_t k = next + 1; k < lines.size(); ++k)
      surface.push_back({parse_point_line(lines[k], source_name, true), lines[k].number});
    if (surface.size() != upper_count + lower_count)
      fail(source_name, counts_line,
           "Lednicer counts line announces " + std::to_string(upper_count) + " upper + " +
               std::to_string(lower_count) + " lower points, but " +
               std::to_string(surface.size()) + " follow");
    points = surfaces_to_selig(surface, upper_count);
  } else {
    points.push_back({first, lines[next].number});
    for (std::size_t k = next + 1; k < lines.size(); ++k)
      points.push_back({parse_point_line(lines[k], source_name, true), lines[k].number});
    if (const std::size_t lower_start = lednicer_restart(points)) points = surfaces_to_selig(points, lower_start);
  }
  return finish_loop(std::move(points), std::move(name), source_name, total_lines);
}

AirfoilPoints read_airfoil_file(const std::string& path) {
  return parse_airfoil(read_input_file(path, "airfoil file"), path);
}

}  // namespace hymesh
