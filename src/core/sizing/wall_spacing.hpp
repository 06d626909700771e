// The first-cell height a target y+ asks for, as CFD pre-processors estimate it before a run:
// from the turbulent flat-plate skin-friction correlation Cf = 0.026 Re^(-1/7) (F. M. White,
// Fluid Mechanics; the one the Pointwise and CFD Online y+ calculators use), the wall shear
// stress tau_w = Cf rho U^2 / 2 gives the friction velocity u_tau = U sqrt(Cf / 2), and y+ =
// u_tau y / nu gives y = y+ L / (Re sqrt(Cf / 2)) with Re = U L / nu based on the chord L.
// An estimate: the real y+ of the first cell is the solver's to report.
#pragma once
#include <string>

namespace hymesh {

struct WallSpacing {
  double skin_friction = 0;    // Cf
  double friction_ratio = 0;   // u_tau / U = sqrt(Cf / 2)
  double first_height = 0;     // y for the target y+, in the chord's units
};

// Throws std::invalid_argument naming the argument when y+, Re or the chord is not positive and
// finite, or when Re is below 1e4 (the correlation is for turbulent boundary layers).
WallSpacing wall_spacing(double y_plus, double reynolds, double chord);

}  // namespace hymesh
