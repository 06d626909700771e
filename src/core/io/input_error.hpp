// The one exception type for bad input. Its message is a single line that names the place
// (file, and the line or the JSON path) and the reason, e.g.
//   "naca.json: loops[1].curves[3].center: arc end (1, 0) is 0.02 off its circle (radius 1)".
// The CLI prints it as it is and exits with status 2, writing no output file.
#pragma once
#include <stdexcept>
#include <string>

namespace hymesh {

struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace hymesh
