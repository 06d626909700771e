// Image comparison for snapshot tests: a pixel differs when any channel differs by more than a
// threshold (8 levels), and two images match when at most a fraction (0.1%) of pixels differ.
// The tolerance absorbs rounding differences between Mesa builds, not changes of the figure.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

namespace hymesh::headless {

struct ImageDiff {
  std::size_t differing = 0;  // pixels over the threshold
  std::size_t total = 0;
  int max_delta = 0;          // largest channel difference anywhere
  bool same_size = true;
  std::vector<std::uint8_t> diff_rgba;  // differing pixels red on a faded copy of the expected image
  double fraction() const { return total ? static_cast<double>(differing) / total : 0.0; }
};

ImageDiff compare_rgba(const std::vector<std::uint8_t>& expected, int expected_w, int expected_h,
                       const std::vector<std::uint8_t>& actual, int actual_w, int actual_h,
                       int threshold = 8);
bool images_match(const ImageDiff& diff, double max_fraction = 0.001);

}  // namespace hymesh::headless
