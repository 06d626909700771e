// `hymesh wall-spacing`: the first-cell height for a target y+, Reynolds number and chord (the
// flat-plate estimate of sizing/wall_spacing.hpp), to put in a ring's `first_height` — or give
// `first_height` as {"yplus": ..., "reynolds": ...} in the domain file and let it be computed.
#include "cli/commands.hpp"
#include "sizing/wall_spacing.hpp"

#include <cstdio>
#include <memory>
#include <stdexcept>

namespace hymesh {

namespace {
struct WallSpacingArgs {
  double y_plus = 1, reynolds = 0, chord = 1;
};
}  // namespace

CommandRun setup_wall_spacing(CLI::App& cmd) {
  cmd.footer("Estimates the wall-normal height of the first cell for a target y+ from the turbulent flat-plate "
             "skin friction Cf = 0.026 Re^(-1/7) (F. M. White; as the common y+ calculators do): y = y+ L / (Re "
             "sqrt(Cf / 2)). The same value is used when a ring's first_height is given as {\"yplus\": Y, "
             "\"reynolds\": RE}.");
  auto args = std::make_shared<WallSpacingArgs>();
  cmd.add_option("--yplus", args->y_plus, "the target y+ of the first cell")->capture_default_str();
  cmd.add_option("--reynolds", args->reynolds, "the Reynolds number based on the chord, at least 1e4")->required();
  cmd.add_option("--chord", args->chord, "the chord, in the domain's length units")->capture_default_str();
  return [args] {
    WallSpacing w;
    try {
      w = wall_spacing(args->y_plus, args->reynolds, args->chord);
    } catch (const std::invalid_argument& e) {
      throw UsageError(e.what());
    }
    std::printf("first_height %.6g  (y+ %.6g, Re %.6g, chord %.6g; Cf %.6g, u_tau/U %.6g)\n", w.first_height,
                args->y_plus, args->reynolds, args->chord, w.skin_friction, w.friction_ratio);
    return 0;
  };
}

}  // namespace hymesh
