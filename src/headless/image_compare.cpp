// Pixel-tolerance image comparison (see image_compare.hpp).
#include "headless/image_compare.hpp"

#include <algorithm>
#include <cstdlib>

namespace hymesh::headless {

ImageDiff compare_rgba(const std::vector<std::uint8_t>& expected, int expected_w, int expected_h,
                       const std::vector<std::uint8_t>& actual, int actual_w, int actual_h,
                       int threshold) {
  ImageDiff diff;
  diff.total = static_cast<std::size_t>(std::max(expected_w, 0)) *
               static_cast<std::size_t>(std::max(expected_h, 0));
  const std::size_t bytes = diff.total * 4;
  if (expected_w != actual_w || expected_h != actual_h || expected.size() != bytes ||
      actual.size() != bytes) {
    diff.same_size = false;
    diff.differing = std::max<std::size_t>(diff.total, 1);
    diff.max_delta = 255;
    return diff;
  }
  diff.diff_rgba.resize(bytes);
  for (std::size_t i = 0; i < diff.total; ++i) {
    int delta = 0;
    for (int c = 0; c < 4; ++c)
      delta = std::max(delta, std::abs(int(expected[4 * i + c]) - int(actual[4 * i + c])));
    diff.max_delta = std::max(diff.max_delta, delta);
    std::uint8_t* out = &diff.diff_rgba[4 * i];
    if (delta > threshold) {
      ++diff.differing;
      out[0] = 255; out[1] = 0; out[2] = 0;
    } else {
      const int grey = (expected[4 * i] + expected[4 * i + 1] + expected[4 * i + 2]) / 3;
      const auto faded = static_cast<std::uint8_t>(191 + grey / 4);
      out[0] = out[1] = out[2] = faded;
    }
    out[3] = 255;
  }
  return diff;
}

bool images_match(const ImageDiff& diff, double max_fraction) {
  return diff.same_size && diff.fraction() <= max_fraction;
}

}  // namespace hymesh::headless
