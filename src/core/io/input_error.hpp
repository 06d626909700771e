// The one exception type for bad input. Its message is a single line that names the place
// (file, and the line or the JSON path) and the reason, e.g.
//   "naca.json: loops[1].curves[3].center: arc end (1, 0) is 0.02 off its circle (radius 1)".
// The CLI prints it as it is and exits with status 2, writing no output file. Messages quote the
// user's own text (keys, names, numbers from a file), so control characters in it are escaped
// here: the message stays one line whatever the input holds.
#pragma once
#include <cstdio>
#include <stdexcept>
#include <string>

namespace hymesh {

struct InputError : std::runtime_error {
  explicit InputError(const std::string& message) : std::runtime_error(one_line(message)) {}

  static std::string one_line(const std::string& text) {
    std::string out;
    out.reserve(text.size());
    for (unsigned char c : text) {
      if (c == '\n') out += "\\n";
      else if (c == '\r') out += "\\r";
      else if (c == '\t') out += "\\t";
      else if (c < 0x20 || c == 0x7f) {
        char buf[8];
        std::snprintf(buf, sizeof buf, "\\x%02x", c);
        out += buf;
      } else {
        out += char(c);
      }
    }
    return out;
  }
};

}  // namespace hymesh
