// Animated GIF encoding with giflib (Debian libgif-dev) for `hymesh animate`. The first frame is
// stored whole; every later frame stores only the bounding rectangle of the pixels that changed
// since the previous frame (its image descriptor's left, top, width and height), the unchanged
// pixels inside that rectangle as a transparent colour index, with disposal "do not dispose", so a
// decoder composes each frame on the previous one. Each stored rectangle has its own local colour
// table holding exactly the colours of its changed pixels (plus the transparent entry, rounded up
// to a power of two): a rectangle with at most 255 colours (256 for the first frame) is stored
// exactly; with more (the 4x multisampled dots and edges have thousands of shades) the 191 most
// frequent are kept exactly, 64 more come from giflib's median cut of the rest, and every rarer
// colour is shown as its nearest table colour. A frame that changes
// nothing is one transparent pixel carrying its delay. A Netscape loop extension makes it loop.
// Before, every frame was stored whole with a median-cut table of its own (giflib's
// GifQuantizeBuffer): the Delaunay run of naca0012 at 800x600, 203 frames, went from 17.5 MB to
// 0.80 MB (its MP4: 0.57 MB). No paper equation.
#pragma once
#include "io/atomic_file.hpp"

#include <cstdint>
#include <string>
#include <vector>

struct GifFileType;

namespace hymesh::headless {

class GifWriter {
 public:
  // Writes into out's file (giflib gets a duplicate of its descriptor, which it closes). Throws
  // OutputError when the file cannot be written, std::runtime_error on a giflib failure.
  GifWriter(const AtomicOutput& out, int width, int height);
  ~GifWriter();
  GifWriter(const GifWriter&) = delete;
  GifWriter& operator=(const GifWriter&) = delete;

  // One frame: width * height * 4 bytes of RGBA, rows from the top (alpha is ignored), shown
  // for delay_centiseconds.
  void frame(const std::vector<std::uint8_t>& rgba, int delay_centiseconds);
  // Finishes the file (the trailer); throws std::runtime_error if giflib cannot.
  void close();

  // What the frames so far cost: how many, how many had a rectangle with more colours than a
  // table holds (so some pixels approximate), and the pixels stored in all rectangles.
  struct Stats {
    std::size_t frames = 0;
    std::size_t approximate_frames = 0;
    std::uint64_t stored_pixels = 0;
  };
  const Stats& stats() const { return stats_; }

 private:
  void check(int status, const char* what) const;
  void put_image(int left, int top, int width, int height, const std::vector<std::uint8_t>& indices,
                 const std::vector<std::uint32_t>& colours, int transparent, int delay_centiseconds);
  std::string path_;
  int width_, height_;
  GifFileType* gif_ = nullptr;
  std::vector<std::uint8_t> previous_;  // the last frame's RGBA as given: changes are found against it
  Stats stats_;
};

}  // namespace hymesh::headless
