// The domain model of paper §2: point -> curve -> loop -> domain. A loop is a closed chain of
// curves (the end of each is the start of the next). Exactly one outer loop, run counter-clockwise;
// holes run clockwise, so the domain is always on the left of every curve. Interior loops are not
// holes: they separate zones (e.g. the outer edge of a structured ring) and the domain goes on on
// both sides of them; they are stored clockwise, like holes, as seen from the unstructured zone
// outside them.
// A Domain also carries its density function and the structured-zone requests of the file.
#pragma once
#include "geometry/curve.hpp"
#include "geometry/polygon.hpp"
#include "sizing/density.hpp"
#include <optional>
#include <string>
#include <vector>

namespace hymesh {

// The coordinate range hymesh meshes in (README "Robustness"), checked when a domain is read:
// every coordinate and length of the file at most kMaxCoordinate in magnitude, and the domain at
// least kMinExtent across and at least kMinRelativeExtent of its largest coordinate. Inside it the
// squared and fourth-power terms of the predicates and the quality measures stay far from
// overflow and underflow (a square of side 1e-45 or 1e155 never finished meshing, one of 1e-170
// had its orientation underflow to zero), and the domain's own points keep 7 or more digits
// beyond its place (a square 1e-15 across at (1, 1) has corners that coincide in doubles).
inline constexpr double kMaxCoordinate = 1e30;
inline constexpr double kMinExtent = 1e-30;
inline constexpr double kMinRelativeExtent = 1e-9;

enum class LoopKind { Outer, Hole, Interior };
const char* loop_kind_name(LoopKind k);

// What an `airfoil` loop was made from and where it was put, for `check`'s summary (README
// "airfoil"): the profile's coordinates are those of its file unless `normalise` asked for unit
// chord with the leading edge at the origin (a formula's are unit chord already).
struct LoopAirfoil {
  std::string source;        // "NACA 0012" or the file's path as given
  bool from_file = false;
  bool normalised = false;   // the file was normalised to unit chord, leading edge at (0, 0)
  double chord = 1, angle_deg = 0;
  Vec2 leading_edge{0, 0}, trailing_edge{0, 0};  // in the world, after placing
};

struct Loop {
  std::string name;
  LoopKind kind = LoopKind::Hole;
  std::vector<Curve> curves;
  std::string json_path;                 // e.g. "loops[1]"
  std::vector<std::string> curve_paths;  // e.g. "loops[1].curves[3]"
  // Boundary names for solvers (MSH physical groups, SU2 markers): a curve's own `name`, else the
  // loop's `boundary` (several loops may share one: 24 holes -> one "cylinders" marker), else the
  // loop's name. curve_names[c] is "" for a curve without a name.
  std::string boundary;
  std::vector<std::string> curve_names;
  std::optional<LoopAirfoil> airfoil;  // set for a loop given as `airfoil`
  const std::string& boundary_of_curve(std::size_t c) const {
    return c < curve_names.size() && !curve_names[c].empty() ? curve_names[c] : boundary.empty() ? name : boundary;
  }
};

// A structured quadrilateral ring between two loops (paper §3.1), as requested in the file.
struct ZoneSpec {
  std::string json_path;           // "zones[0]"
  int inner_loop = -1;             // index into Domain::loops (a hole)
  int outer_loop = -1;             // interior loop or the outer loop; -1 when offset is used
  double offset_distance = 0;      // > 0: the zone's outer loop is the inner loop offset by this
  int layers = 2;                  // k
  std::string distribution = "uniform";  // uniform | geometric | tanh
  double first_height = 0;         // geometric: first layer height in length units (0: use ratio)
  double growth_ratio = 1.2;       // geometric
  double tanh_beta = 2.0;          // tanh
  std::string outer_reading = "interpolate";  // interpolate | control-points
  int outer_start = -1;            // index of the outer loop point facing u = 0 (-1: nearest)
  // chord: the paper's H(u,v); normal: columns normal to the wall (structured/normal_columns.hpp),
  // thickness from first_height, ratio and layers (offset_distance then holds the thickness).
  std::string columns = "chord";
};

struct Domain {
  std::string name;
  std::string source_file;  // the file it came from, for messages
  std::vector<Loop> loops;  // loops[outer_index()] is the outer loop
  DensityFunction density;
  std::vector<ZoneSpec> zones;
  std::vector<std::string> warnings;  // e.g. loops reversed to the domain-on-the-left convention

  int outer_index() const;
  BBox bounds() const;
};

// Closed polygon approximating a loop (curve ends included once), for area and inside tests.
std::vector<Vec2> loop_polygon(const Loop& loop, int min_pieces_per_curve = 16);

// Checks the domain (paper §2 rules) and fixes orientation, adding a warning per reversed loop.
// Throws InputError with a one-line "FILE: PATH: reason" message:
//  open loop (which curves, gap), self-intersecting loop or two crossing loops (which curves, where),
//  not exactly one outer loop, hole outside the outer loop, degenerate curves, NaN/inf.
void validate_and_orient(Domain& d);

// Checks the structured-zone requests against the loops (after validate_and_orient), throwing
// InputError "FILE: zones[i]: reason": two rings round one hole, and an offset ring reaching
// another loop's first point (so it would enclose that loop, which no crossing test sees).
void validate_zones(const Domain& d);

// The signed area of loop_polygon(loop, min_pieces_per_curve) (segments taken in one piece, which
// is the same area up to rounding), computed curve by curve without building the polygon.
double loop_signed_area(const Loop& loop, int min_pieces_per_curve);

// Area of the domain: outer loop minus holes (interior loops do not subtract).
double domain_area(const Domain& d);

}  // namespace hymesh
