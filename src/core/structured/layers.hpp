// Layer distributions of a structured ring (paper §3.1, the v_j of eq. 17): the heights
// 0 = v_0 < v_1 < ... < v_k = 1 at which each column of the ring map is cut, uniform, geometric
// (optionally from a first-layer height) or two-sided tanh.
#pragma once
#include "structured/ring_map.hpp"
#include <optional>
#include <vector>

namespace hymesh {

enum class LayerKind { Uniform, Geometric, Tanh };
struct LayerSpec {
  LayerKind kind = LayerKind::Uniform;
  int layers = 1;  // k
  // Geometric only: the height of the first layer in length units. When set, the growth ratio is
  // solved for so that the first layer has this height; otherwise `ratio` is used.
  std::optional<double> first_height;
  double ratio = 1.2;      // Geometric: height of layer j+1 / height of layer j
  double tanh_beta = 3.0;  // Tanh: clustering strength (> 0; small beta is nearly uniform)
};
// Uniform: v_j = j/k. Geometric: v_j = (r^j - 1)/(r^k - 1) (r = 1 is uniform); with a first
// height h1, v_1 = h1 / ring_width and r is found by bisection (to ~1e-13 relative, far inside
// the 1% asked for). Tanh (two-sided, Vinokur-like, clustered at both loops):
// v_j = 0.5 (1 + tanh(beta (j/k - 0.5)) / tanh(beta/2)).
// ring_width is only used for a first height. Throws std::invalid_argument for k < 1, a
// non-positive ratio or beta, or a first height that cannot be met (h1 >= ring_width, or k = 1
// and h1 != ring_width).
std::vector<double> layer_params(const LayerSpec& spec, double ring_width);
// The ratio r with (r - 1)/(r^k - 1) = v1 (0 < v1 < 1, k >= 2).
double geometric_ratio_for_first_layer(double v1, int k);

// One v-vector per column i. The ring width varies with u, so with a first height each column
// gets its own ratio from width_i = |s'(u_i) - r'(u_i)|; the first cell is then exactly h1 long
// measured along the column (the segment from P_i to s'(u_i)); its height normal to the inner
// loop is h1 times the sine of the angle between column and loop, which is 1 on a straight ring.
// Without a first height every column gets layer_params(spec, width) (identical vectors).
std::vector<std::vector<double>> column_layer_params(const RingMap& map, const LayerSpec& spec);

}  // namespace hymesh
