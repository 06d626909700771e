// How a SceneField (scene.hpp) is coloured, shared by the GL renderer and the SVG writer so both
// draw the same colours: its values mapped to [0, 1] (logarithmically when the range spans more
// than a factor of 10), the colour map (viridis, a perceptually uniform map that colour-blind
// readers and greyscale print still read in order: van der Walt & Smith, matplotlib 2015; here
// its 9-stop table, interpolated linearly), the legend's ticks, and the palette the rest of a
// figure is drawn with over a field (element fills made transparent so the colours show through
// the mesh edges). No paper equation: presentation only.
#pragma once
#include "scene/scene.hpp"

#include <array>
#include <string>
#include <vector>

namespace hymesh {

// The colour map's stops, equally spaced over [0, 1].
inline constexpr int kColourMapStops = 9;
const std::array<Rgba, kColourMapStops>& colour_map_stops(const std::string& name);
// The colour at t (clamped to [0, 1]), interpolated between the stops.
Rgba colour_map_colour(const std::string& name, double t);

// True when a range [lo, hi] (lo > 0) is shown on a logarithmic scale: hi > 10 lo.
bool wants_log_scale(double lo, double hi);
// The value v of field f mapped to [0, 1] (clamped; lo == hi maps everything to 0.5).
double field_parameter(const SceneField& f, double v);

// The legend's tick values inside [lo, hi], increasing: on a log scale the powers of ten (with
// 2 and 5 times them when the range spans fewer than three decades), on a linear one 1, 2 or 5
// times a power of ten, about five of them; at least lo and hi when no such value falls inside.
std::vector<double> field_ticks(const SceneField& f);
// A tick's text: three significant digits, no trailing zeros ("0.003", "0.25", "1.5", "20").
std::string tick_text(double v);

// The palette to draw the rest of a scene with over a field: triangle and quad fills transparent.
Palette palette_over_field(Palette p);

}  // namespace hymesh
