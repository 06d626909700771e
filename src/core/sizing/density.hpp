// The mesh density (element size) function h(x, y) of the paper (§3): the boundary sampling, the
// structured zones' inner loop and the advancing front all read the same h.
// A density is the minimum of one or more terms:
//  - constant:  h = h0;
//  - distance:  h = clamp(h0 + growth * d, hmin, hmax), d the distance to a set of points and/or
//               loops (the paper's "affine function of the distance from the heads and tails").
// Construction validates that h is positive and finite everywhere (see validate()).
#pragma once
#include "geometry/vec.hpp"
#include <string>
#include <vector>

namespace hymesh {

struct DensityTerm {
  enum class Kind { Constant, Distance };
  Kind kind = Kind::Constant;
  double h0 = 1;
  double growth = 0;  // per unit distance
  double hmin = 0;    // 0: no lower clamp
  double hmax = 0;    // 0: no upper clamp
  std::vector<Vec2> points;                // distance sources
  std::vector<std::pair<Vec2, Vec2>> segments;  // flattened source loops
  std::string json_path;                   // for error messages

  double distance_to_sources(Vec2 p) const;
  double evaluate(Vec2 p) const;
};

struct DensityFunction {
  std::vector<DensityTerm> terms;

  double operator()(Vec2 p) const;
  // Throws InputError "FILE: PATH: reason" when a term can give h <= 0, NaN or inf anywhere.
  void validate(const std::string& file) const;
  // Smallest h the function can give (a lower bound), for element-count estimates.
  double lower_bound() const;
};

}  // namespace hymesh
