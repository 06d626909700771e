// Animated GIF encoding (see gif_writer.hpp): the changed rectangle of each frame, exact local
// colour tables, a transparent index for what did not change.
#include "headless/gif_writer.hpp"

#include <gif_lib.h>
#include <algorithm>
#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <unistd.h>
#include <unordered_map>

namespace hymesh::headless {

namespace {

std::uint32_t rgb_at(const std::vector<std::uint8_t>& rgba, std::size_t k) {
  return std::uint32_t(rgba[4 * k]) << 16 | std::uint32_t(rgba[4 * k + 1]) << 8 | std::uint32_t(rgba[4 * k + 2]);
}

}  // namespace

GifWriter::GifWriter(const AtomicOutput& out, int width, int height) : path_(out.path()), width_(width), height_(height) {
  const int fd = ::dup(out.fd());
  if (fd < 0) throw OutputError(path_ + ": cannot write (" + std::strerror(errno) + ")");
  int error = 0;
  gif_ = EGifOpenFileHandle(fd, &error);
  if (!gif_) {
    ::close(fd);
    throw OutputError(path_ + ": cannot write GIF (" + GifErrorString(error) + ")");
  }
  EGifSetGifVersion(gif_, true);  // GIF89a: graphics control extensions (delay, transparency)
  check(EGifPutScreenDesc(gif_, width, height, 8, 0, nullptr), "screen descriptor");
  static const char kApplication[] = "NETSCAPE2.0";
  static const unsigned char kLoopForever[] = {1, 0, 0};
  check(EGifPutExtensionLeader(gif_, APPLICATION_EXT_FUNC_CODE), "loop extension");
  check(EGifPutExtensionBlock(gif_, 11, kApplication), "loop extension");
  check(EGifPutExtensionBlock(gif_, 3, kLoopForever), "loop extension");
  check(EGifPutExtensionTrailer(gif_), "loop extension");
}

GifWriter::~GifWriter() {
  if (gif_) EGifCloseFile(gif_, nullptr);
}

void GifWriter::frame(const std::vector<std::uint8_t>& rgba, int delay_centiseconds) {
  const std::size_t n = std::size_t(width_) * std::size_t(height_);
  if (rgba.size() != 4 * n) throw std::invalid_argument(path_ + ": a GIF frame of the wrong size");
  const bool first = previous_.empty();
  auto changed = [&](std::size_t k) { return first || rgb_at(rgba, k) != rgb_at(previous_, k); };

  // The rectangle [x0, x1) x [y0, y1) of the changed pixels (the whole image for the first frame).
  int x0 = 0, y0 = 0, x1 = width_, y1 = height_;
  if (!first) {
    x0 = width_, y0 = height_, x1 = 0, y1 = 0;
    for (int y = 0; y < height_; ++y)
      for (int x = 0; x < width_; ++x)
        if (changed(std::size_t(y) * std::size_t(width_) + std::size_t(x))) {
          x0 = std::min(x0, x), x1 = std::max(x1, x + 1);
          y0 = std::min(y0, y), y1 = std::max(y1, y + 1);
        }
  }
  ++stats_.frames;
  if (x1 <= x0) {  // nothing changed: one transparent pixel carries the delay
    put_image(0, 0, 1, 1, {0}, {0}, 0, delay_centiseconds);
    ++stats_.stored_pixels;
    return;
  }
  const int w = x1 - x0, h = y1 - y0;
  auto pixel = [&](int i, int j) { return std::size_t(y0 + j) * std::size_t(width_) + std::size_t(x0 + i); };

  // The changed pixels' colours and how many pixels have each.
  std::unordered_map<std::uint32_t, std::uint32_t> counts;
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i)
      if (const std::size_t k = pixel(i, j); changed(k)) ++counts[rgb_at(rgba, k)];
  // The table: every colour when there are at most `limit` (one entry stays for transparency
  // after the first frame). With more (the rarer antialiasing shades of edges and dots), the
  // limit - kShades most frequent exactly and kShades from giflib's median cut of the rest; each
  // rarer colour is then shown as its nearest table colour.
  constexpr std::size_t kShades = 64;
  const std::size_t limit = first ? 256 : 255;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> by_count(counts.begin(), counts.end());  // colour, count
  std::sort(by_count.begin(), by_count.end(),
            [](const auto& a, const auto& b) { return a.second != b.second ? a.second > b.second : a.first < b.first; });
  const std::size_t kept = by_count.size() <= limit ? by_count.size() : limit - kShades;
  std::vector<std::uint32_t> colours;
  std::unordered_map<std::uint32_t, std::uint8_t> index;
  for (std::size_t c = 0; c < kept; ++c) {
    colours.push_back(by_count[c].first);
    index.emplace(by_count[c].first, std::uint8_t(c));
  }
  if (kept < by_count.size()) {
    std::vector<GifByteType> r, g, b;
    for (std::size_t c = kept; c < by_count.size(); ++c)
      for (std::uint32_t copies = 0; copies < by_count[c].second; ++copies)
        r.push_back(GifByteType(by_count[c].first >> 16)), g.push_back(GifByteType(by_count[c].first >> 8)),
            b.push_back(GifByteType(by_count[c].first));
    std::vector<GifByteType> unused(r.size());
    int size = int(kShades);
    GifColorType table[256] = {};
    check(GifQuantizeBuffer(unsigned(r.size()), 1, &size, r.data(), g.data(), b.data(), unused.data(), table),
          "colour quantisation");
    for (int c = 0; c < size; ++c)
      colours.push_back(std::uint32_t(table[c].Red) << 16 | std::uint32_t(table[c].Green) << 8 | table[c].Blue);
  }
  auto channel = [](std::uint32_t c, int shift) { return int((c >> shift) & 0xff); };
  for (std::size_t c = kept; c < by_count.size(); ++c) {
    const std::uint32_t colour = by_count[c].first;
    std::size_t best = 0;
    long best_distance = -1;
    for (std::size_t t = 0; t < colours.size(); ++t) {
      long distance = 0;
      for (int shift : {16, 8, 0}) {
        const long d = channel(colour, shift) - channel(colours[t], shift);
        distance += d * d;
      }
      if (best_distance < 0 || distance < best_distance) best = t, best_distance = distance;
    }
    index.emplace(colour, std::uint8_t(best));
  }
  if (by_count.size() > kept) ++stats_.approximate_frames;

  std::vector<std::uint8_t> indices(std::size_t(w) * std::size_t(h));
  const std::uint8_t transparent = std::uint8_t(first ? 0 : colours.size());
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) {
      const std::size_t k = pixel(i, j);
      indices[std::size_t(j) * std::size_t(w) + std::size_t(i)] = changed(k) ? index.at(rgb_at(rgba, k)) : transparent;
    }
  put_image(x0, y0, w, h, indices, colours, first ? -1 : int(colours.size()), delay_centiseconds);
  stats_.stored_pixels += std::uint64_t(w) * std::uint64_t(h);
  previous_ = rgba;
}

void GifWriter::put_image(int left, int top, int width, int height, const std::vector<std::uint8_t>& indices,
                          const std::vector<std::uint32_t>& colours, int transparent, int delay_centiseconds) {
  GraphicsControlBlock gcb{};
  gcb.DisposalMode = DISPOSE_DO_NOT;  // the next frame is drawn over this one
  gcb.UserInputFlag = false;
  gcb.DelayTime = delay_centiseconds;
  gcb.TransparentColor = transparent >= 0 ? transparent : NO_TRANSPARENT_COLOR;
  GifByteType extension[4];
  EGifGCBToExtension(&gcb, extension);
  check(EGifPutExtension(gif_, GRAPHICS_EXT_FUNC_CODE, 4, extension), "frame delay");

  // The local table: the colours, then the transparent entry, rounded up to a power of two.
  const std::size_t used = std::max(colours.size(), std::size_t(transparent + 1));
  int table_size = 2;
  while (std::size_t(table_size) < used) table_size *= 2;
  GifColorType table[256] = {};
  for (std::size_t c = 0; c < colours.size(); ++c)
    table[c] = GifColorType{GifByteType(colours[c] >> 16), GifByteType(colours[c] >> 8), GifByteType(colours[c])};
  ColorMapObject* map = GifMakeMapObject(table_size, table);
  if (!map) throw std::runtime_error(path_ + ": out of memory for a colour map");
  const int ok = EGifPutImageDesc(gif_, left, top, width, height, false, map);
  GifFreeMapObject(map);
  check(ok, "image descriptor");
  for (int y = 0; y < height; ++y)
    check(EGifPutLine(gif_, const_cast<GifByteType*>(indices.data()) + std::size_t(y) * std::size_t(width), width),
          "pixels");
}

void GifWriter::close() {
  int error = 0;
  GifFileType* g = gif_;
  gif_ = nullptr;
  if (EGifCloseFile(g, &error) != GIF_OK)
    throw std::runtime_error(path_ + ": cannot finish the GIF (" + GifErrorString(error) + ")");
}

void GifWriter::check(int status, const char* what) const {
  if (status != GIF_OK)
    throw std::runtime_error(path_ + ": GIF " + what + " failed (" + GifErrorString(gif_ ? gif_->Error : 0) + ")");
}

}  // namespace hymesh::headless
