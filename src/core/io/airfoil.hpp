// Airfoil profiles as point loops: the NACA 4-digit formulas and the two common coordinate file
// formats (Selig and Lednicer, as in the UIUC airfoil database). The result is a plain list of
// points for the caller to turn into boundary curves (paper §2: a domain boundary is a set of
// closed loops; an airfoil is a typical inner loop around which the structured layer of §3.1 is
// built). Nothing here depends on the curve code.
//
// Point order (the "Selig order"): trailing edge -> upper surface -> leading edge -> lower surface,
// back towards the trailing edge. In the usual x-right / y-up view, with the leading edge at the
// left (x = 0) and the trailing edge at the right (x = 1), this runs COUNTER-CLOCKWISE: the loop
// goes leftwards over the top and rightwards along the bottom, so its shoelace area is positive.
// Files whose points run the other way (TE -> lower -> LE -> upper) are reversed on reading, so the
// loop is always counter-clockwise and always starts at the trailing edge.
#pragma once
#include "geometry/vec.hpp"

#include <string>
#include <string_view>
#include <vector>

namespace hymesh {

struct AirfoilPoints {
  std::string name;
  // Selig order, counter-clockwise. The loop is implicitly closed by the edge points.back() ->
  // points.front(). With a sharp trailing edge the last point does NOT repeat the first; with a
  // blunt one (blunt_trailing_edge) the first point is the upper and the last the lower trailing
  // edge point, and the caller closes the loop with a straight segment between them.
  std::vector<Vec2> points;
  bool blunt_trailing_edge = false;
};

// NACA 4-digit section "MPTT" (e.g. "0012", "2412") of unit chord, leading edge at (0, 0),
// trailing edge at (1, 0): maximum camber M/100 at P/10 of the chord, thickness TT/100, with the
// standard thickness polynomial
//   y_t = 5 t (0.2969 sqrt(x) - 0.1260 x - 0.3516 x^2 + 0.2843 x^3 + a4 x^4),
// a4 = -0.1036 for a closed (sharp) trailing edge, -0.1015 for the original open (blunt) one, and
// the thickness laid off perpendicular to the two-parabola mean line.
// points_per_side (>= 3) chord stations from x = 0 to x = 1 are used on each surface; they are
// x_i = (1 - cos(pi i / (n-1))) / 2 with cosine spacing (clustered at both edges), i / (n-1)
// otherwise. The leading edge point is shared, so the loop has 2n-2 points when closed and 2n-1
// (blunt) when open. Throws std::invalid_argument for malformed digits or n < 3.
AirfoilPoints naca4(const std::string& digits, int points_per_side, bool closed_te = true,
                    bool cosine_spacing = true);

// NACA 5-digit section "LPQTT" (e.g. "23012"): design lift coefficient 0.15 L, the mean line's
// maximum camber near P/20 of the chord (Q = 0 normal, 1 reflexed), thickness TT/100, with the
// tabulated mean-line constants of Abbott & von Doenhoff (1959) and the 4-digit thickness
// distribution. Same point layout and arguments as naca4. Throws std::invalid_argument for a
// malformed or untabulated designation.
AirfoilPoints naca5(const std::string& digits, int points_per_side, bool closed_te = true,
                    bool cosine_spacing = true);

// Where a profile's own coordinates (those of its formula or its file) go in the world: scaled by
// chord about the own origin, then rotated about it by the angle of attack, then moved by
// leading_edge. For a unit-chord profile (leading edge at the origin, chord along +x, as naca4
// gives and normalise_airfoil makes) the leading edge lands on `leading_edge`. A positive angle
// is nose up: the profile turns CLOCKWISE, so the trailing edge moves down. The rotation keeps the
// loop counter-clockwise. Density sources given relative to a body (domain JSON `relative_to`)
// go through the same map, so they follow the body.
struct AirfoilPlacement {
  double chord = 1;
  double angle_deg = 0;
  Vec2 leading_edge{0, 0};
  Vec2 to_world(Vec2 own) const;
};

// Places a profile in the world by `placement` (see above). Throws std::invalid_argument when the
// chord is not positive and finite.
void place_airfoil(AirfoilPoints& airfoil, const AirfoilPlacement& placement);
void place_airfoil(AirfoilPoints& airfoil, double chord, double angle_deg, Vec2 leading_edge_pos);

// The trailing edge of a profile: its first point when sharp, the midpoint of the blunt edge
// otherwise; and its leading edge: the point farthest from the trailing edge (the usual
// definition, which makes the chord line the longest line from the trailing edge).
Vec2 airfoil_trailing_edge(const AirfoilPoints& airfoil);
Vec2 airfoil_leading_edge(const AirfoilPoints& airfoil);

// Moves, turns and scales a profile so that its leading edge is at (0, 0) and its trailing edge at
// (1, 0) (to rounding): the unit-chord frame of the formulas, for files in any frame (a flap
// stored where it sits behind the main element, a chord of 100 in millimetres, a profile at an
// angle). Throws std::invalid_argument when the two edges coincide.
void normalise_airfoil(AirfoilPoints& airfoil);

// Reads an airfoil coordinate file. The format is detected:
//  * Selig: an optional name line, then "x y" pairs TE -> upper -> LE -> lower -> TE.
//  * Lednicer: a name line, a counts line "NU. NL." (both values > 1 and whole), then the NU upper
//    surface points LE -> TE and the NL lower surface points LE -> TE (blank lines between the
//    groups). Converted to Selig order; the lower surface's leading edge point is dropped when it
//    repeats the upper one.
//  * Lednicer without the counts line: the upper surface LE -> TE, then the lower LE -> TE (a
//    blank line between them or not). Recognised by its shape: the run starts at the leading edge
//    (least x) and jumps exactly once from the trailing edge back to the leading edge.
// The first non-blank line is a name line when its first token is not a number (one starting with
// a digit, sign or point, so "NACA 0012" and "NAN AIRFOIL" are names). Without one the
// name is the file's stem ("e211" for ".../e211.dat"). Blank lines are ignored; numbers may be
// separated by blanks, tabs or commas. When the first and last points coincide (within 1e-9 of the
// profile size) the duplicate is dropped; when they differ the trailing edge is blunt.
// Throws InputError with a one-line message "FILE:LINE: reason" for: an empty file or no
// coordinates, non-numeric text, a line with one (or more than two) numbers, NaN or infinity,
// fewer than 5 distinct points, duplicate consecutive points, a Lednicer counts line that is not
// whole numbers or does not match the points that follow, a loop that crosses or touches itself
// (crossed upper/lower surfaces, or a surface folding back), or a loop enclosing no area.
AirfoilPoints read_airfoil_file(const std::string& path);

// The same from text already in memory; source_name stands for the file name in messages and
// gives the default name.
AirfoilPoints parse_airfoil(std::string_view text, const std::string& source_name);

}  // namespace hymesh
