// The first-cell height for a target y+ (see wall_spacing.hpp for the correlation).
#include "sizing/wall_spacing.hpp"

#include <cmath>
#include <stdexcept>

namespace hymesh {

WallSpacing wall_spacing(double y_plus, double reynolds, double chord) {
  auto positive = [](double v, const char* what) {
    if (!(v > 0) || !std::isfinite(v)) throw std::invalid_argument(std::string(what) + " must be positive and finite");
  };
  positive(y_plus, "y+");
  positive(reynolds, "the Reynolds number");
  positive(chord, "the chord");
  if (reynolds < 1e4)
    throw std::invalid_argument("the Reynolds number must be at least 1e4: the skin-friction correlation is for "
                                "turbulent boundary layers");
  WallSpacing w;
  w.skin_friction = 0.026 / std::pow(reynolds, 1.0 / 7.0);
  w.friction_ratio = std::sqrt(0.5 * w.skin_friction);
  w.first_height = y_plus * chord / (reynolds * w.friction_ratio);
  return w;
}

}  // namespace hymesh
